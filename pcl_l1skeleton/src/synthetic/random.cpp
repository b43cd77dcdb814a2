/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/random.h>

#include <cmath>
#include <limits>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
std::uint64_t
deriveSeed(std::uint64_t seed, std::uint64_t stream)
{
  // SplitMix64 (Steele, Lea, Flood 2014) of the seed shifted by a multiple of the stream:
  // nearby seeds and streams give unrelated engine seeds.
  std::uint64_t z = seed + (stream + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double
Random::uniform()
{
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double
Random::uniform(double lo, double hi)
{
  return lo + (hi - lo) * uniform();
}

std::size_t
Random::index(std::size_t n)
{
  if (n <= 1)
    return 0;
  const std::uint64_t range = n;
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  // Accept 0 .. last, a multiple of range values (2^64 - 2^64 mod range): taking the rest
  // too would make the low residues more likely than the high ones.
  const std::uint64_t last = max - (max % range + 1) % range;
  std::uint64_t x = engine_();
  while (x > last)
    x = engine_();
  return static_cast<std::size_t>(x % range);
}

double
Random::normal()
{
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

Eigen::Vector3d
Random::unitVector()
{
  double x1, x2, s;
  do {
    x1 = 2.0 * uniform() - 1.0;
    x2 = 2.0 * uniform() - 1.0;
    s = x1 * x1 + x2 * x2;
  } while (s >= 1.0);
  const double t = 2.0 * std::sqrt(1.0 - s);
  return {x1 * t, x2 * t, 1.0 - 2.0 * s};
}

Eigen::Vector2d
Random::unitCircle()
{
  double x, y, s;
  do {
    x = 2.0 * uniform() - 1.0;
    y = 2.0 * uniform() - 1.0;
    s = x * x + y * y;
  } while (s >= 1.0 || s < 1e-12);
  const double inv = 1.0 / std::sqrt(s);
  return {x * inv, y * inv};
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
