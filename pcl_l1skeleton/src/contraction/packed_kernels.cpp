/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/contraction/kernel.h>
#include <pcl_l1skeleton/contraction/packed_kernels.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// Each run is summed in single precision (vector lanes), the runs in double: a run holds at
// most a row of cells, so the float sums stay short.
// The entries of the runs copied into one contiguous block, so that the sums below run as
// one long vector loop: runs are rows of a few cells, too short to vectorize one by one.
struct Gathered
{
  std::vector<float> x, y, z, w;
  std::vector<int> index;

  void
  fill(const PackedCloud& c, const std::vector<UniformGrid::Run>& runs, bool with_index)
  {
    std::size_t n = 0;
    for (const auto& run : runs)
      n += run[1] - run[0];
    x.resize(n);
    y.resize(n);
    z.resize(n);
    w.resize(n);
    index.resize(with_index ? n : 0);
    std::size_t at = 0;
    for (const auto& run : runs) {
      const std::size_t len = run[1] - run[0];
      std::copy_n(c.x() + run[0], len, x.data() + at);
      std::copy_n(c.y() + run[0], len, y.data() + at);
      std::copy_n(c.z() + run[0], len, z.data() + at);
      std::copy_n(c.w() + run[0], len, w.data() + at);
      if (with_index)
        std::copy_n(c.index() + run[0], len, index.data() + at);
      at += len;
    }
  }
};

Gathered&
scratch()
{
  static thread_local Gathered g;
  return g;
}

// The vector loops take plain pointers and a count, and write their sums through a pointer:
// that keeps them simple enough for the compiler to vectorize (four or eight entries per
// instruction).
template <bool L1>
void
attractionLoop(const float* px, const float* py, const float* pz, const float* pw,
               std::ptrdiff_t n, const float q[3], float k, float g2, float h2, float out[4])
{
  float sx = 0.0f, sy = 0.0f, sz = 0.0f, st = 0.0f;
#pragma omp simd reduction(+ : sx, sy, sz, st)
  for (std::ptrdiff_t j = 0; j < n; ++j) {
    float dx = px[j] - q[0], dy = py[j] - q[1], dz = pz[j] - q[2];
    const float d2 = dx * dx + dy * dy + dz * dz;
    const float inv = L1 ? 1.0f / std::sqrt(std::max(d2, g2)) : 1.0f;
    // The kernel is evaluated on every lane and then masked: a conditional call would
    // keep the loop from vectorizing.
    float a = negExp(k * d2) * pw[j] * inv;
    a = d2 <= h2 ? a : 0.0f;
    // A masked entry may be so far away that its offset overflowed: 0 * inf would poison
    // the sums.
    dx = a > 0.0f ? dx : 0.0f;
    dy = a > 0.0f ? dy : 0.0f;
    dz = a > 0.0f ? dz : 0.0f;
    sx += a * dx;
    sy += a * dy;
    sz += a * dz;
    st += a;
  }
  out[0] = sx;
  out[1] = sy;
  out[2] = sz;
  out[3] = st;
}

// d = x - x_i', as in repulsionTerm() and computeDirectionality(); out: the covariance
// xx xy xz yy yz zz, the repulsion offset and total; count: the entries within h.
void
sampleLoop(const float* px, const float* py, const float* pz, const int* idx, std::ptrdiff_t n,
           const float q[3], int skip, float k, float g2, float h2, float out[10], int* count)
{
  float cxx = 0.0f, cxy = 0.0f, cxz = 0.0f, cyy = 0.0f, cyz = 0.0f, czz = 0.0f;
  float ox = 0.0f, oy = 0.0f, oz = 0.0f, ot = 0.0f;
  int c = 0;
#pragma omp simd reduction(+ : cxx, cxy, cxz, cyy, cyz, czz, ox, oy, oz, ot, c)
  for (std::ptrdiff_t j = 0; j < n; ++j) {
    float dx = q[0] - px[j], dy = q[1] - py[j], dz = q[2] - pz[j];
    const float d2 = dx * dx + dy * dy + dz * dz;
    // Masks rather than one combined condition: this form vectorizes. theta(h) = exp(-4)
    // is far above zero, so t > 0 exactly for the entries that count.
    float t = negExp(k * d2);
    t = d2 <= h2 ? t : 0.0f;
    t = idx[j] != skip ? t : 0.0f;
    dx = t > 0.0f ? dx : 0.0f; // as in attractionLoop: no 0 * inf
    dy = t > 0.0f ? dy : 0.0f;
    dz = t > 0.0f ? dz : 0.0f;
    const float b = t / std::max(d2, g2);
    cxx += t * dx * dx;
    cxy += t * dx * dy;
    cxz += t * dx * dz;
    cyy += t * dy * dy;
    cyz += t * dy * dz;
    czz += t * dz * dz;
    ox += b * dx;
    oy += b * dy;
    oz += b * dz;
    ot += b;
    c += t > 0.0f ? 1 : 0;
  }
  out[0] = cxx;
  out[1] = cxy;
  out[2] = cxz;
  out[3] = cyy;
  out[4] = cyz;
  out[5] = czz;
  out[6] = ox;
  out[7] = oy;
  out[8] = oz;
  out[9] = ot;
  *count = c;
}

// The query in the cloud's frame and the constants of theta and of the guarded distance,
// in single precision.
struct Query
{
  float q[3];
  float k;  // 4 / h^2: theta(r) = exp(-k r^2)
  float g2; // (kMinDistanceRatio h)^2
  float h2; // h^2
};

// Everything in the cloud's unit (PackedCloud::scale()).
Query
makeQuery(const PackedCloud& c, const Eigen::Vector3d& x, double h_true)
{
  const Eigen::Vector3d r = (x - c.origin()) / c.scale();
  const double h = h_true / c.scale();
  const float g = static_cast<float>(kMinDistanceRatio * h);
  return {{static_cast<float>(r.x()), static_cast<float>(r.y()), static_cast<float>(r.z())},
          static_cast<float>(4.0 / (h * h)),
          g * g,
          static_cast<float>(h * h)};
}

// Summed in single precision (vector lanes); a neighbourhood holds a few hundred entries.
template <bool L1>
AttractionSums
attractionOverRuns(const PackedCloud& c, const std::vector<UniformGrid::Run>& runs, const Eigen::Vector3d& x, double h)
{
  const Query q = makeQuery(c, x, h);
  Gathered& e = scratch();
  e.fill(c, runs, false);
  float sums[4];
  attractionLoop<L1>(e.x.data(), e.y.data(), e.z.data(), e.w.data(),
                     static_cast<std::ptrdiff_t>(e.x.size()), q.q, q.k, q.g2, q.h2, sums);
  // Back to the cloud's own units (powers of two: exact): offsets scale with s, and the
  // L1 weight theta / r with 1 / s.
  const double s = c.scale();
  AttractionSums out;
  out.offset = Eigen::Vector3d(sums[0], sums[1], sums[2]) * (L1 ? 1.0 : s);
  out.total = sums[3] / (L1 ? s : 1.0);
  return out;
}
} // namespace

AttractionSums
packedAttraction(const PackedCloud& cloud,
                 const std::vector<UniformGrid::Run>& runs,
                 const Eigen::Vector3d& x,
                 double h,
                 AttractionWeight weight_kind)
{
  return weight_kind == AttractionWeight::L1Median ? attractionOverRuns<true>(cloud, runs, x, h)
                                                   : attractionOverRuns<false>(cloud, runs, x, h);
}

SampleSums
packedSampleSums(const PackedCloud& samples,
                 const std::vector<UniformGrid::Run>& runs,
                 const Eigen::Vector3d& x,
                 int skip,
                 double h)
{
  const Query q = makeQuery(samples, x, h);
  Gathered& e = scratch();
  e.fill(samples, runs, true);
  float sums[10];
  int count = 0;
  sampleLoop(e.x.data(), e.y.data(), e.z.data(), e.index.data(),
             static_cast<std::ptrdiff_t>(e.x.size()), q.q, skip, q.k, q.g2, q.h2, sums, &count);
  // Back to the cloud's own units (powers of two: exact): d d^T scales with s^2, and the
  // repulsion weight theta / r^2 with 1 / s^2.
  const double s = samples.scale();
  SampleSums out;
  out.covariance << sums[0], sums[1], sums[2], sums[1], sums[3], sums[4], sums[2], sums[4], sums[5];
  out.covariance *= s * s;
  out.offset = Eigen::Vector3d(sums[6], sums[7], sums[8]) / s;
  out.total = sums[9] / (s * s);
  out.neighbors = count;
  return out;
}

} // namespace l1skeleton
} // namespace pcl
