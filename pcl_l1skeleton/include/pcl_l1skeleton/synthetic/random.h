/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <random>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
/** \brief A seed for one of several independent random streams derived from one user seed
 *  (SplitMix64 of seed and stream), so that, e.g., the noise of a scan does not change when
 *  another degradation draws more numbers.
 * \param[in] seed the user seed
 * \param[in] stream a constant naming the stream
 * \return the seed of that stream */
std::uint64_t
deriveSeed(std::uint64_t seed, std::uint64_t stream);

/** \brief Random numbers that are the same with every standard library.
 *
 * std::mt19937_64 is specified bit for bit by the standard, but the distributions of
 * <random> are not; so every value here is mapped from the raw 64-bit output by our own
 * formulas, using only arithmetic, std::sqrt (exact in IEEE 754) and, for normal(), std::log.
 * \note Not thread-safe: use one instance per thread.
 */
class Random
{
public:
  /** \brief Seed the engine (std::mt19937_64 seeded with seed). */
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /** \brief The next raw 64-bit output of the engine. */
  std::uint64_t
  raw()
  {
    return engine_();
  }

  /** \brief Uniform in [0, 1): the top 53 bits of one raw output times 2^-53. */
  double
  uniform();

  /** \brief Uniform in [lo, hi). */
  double
  uniform(double lo, double hi);

  /** \brief Uniform integer in [0, n) without modulo bias (rejection of the top remainder).
   * \param[in] n the number of values (> 0; 0 returns 0) */
  std::size_t
  index(std::size_t n);

  /** \brief Standard normal value (Marsaglia's polar method; the second value of each pair
   *  is kept for the next call). */
  double
  normal();

  /** \brief Uniformly distributed unit vector in 3D (Marsaglia 1972: no trigonometry). */
  Eigen::Vector3d
  unitVector();

  /** \brief Uniformly distributed unit vector in 2D (rejection from the square). */
  Eigen::Vector2d
  unitCircle();

private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
