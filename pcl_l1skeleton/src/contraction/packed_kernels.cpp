/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/contraction/kernel.h>
#include <pcl_l1skeleton/contraction/packed_kernels.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// The vector loops work on eight entries at a time in GCC/Clang vector types: eight
// partial sums per quantity, added in a fixed order at the end; entries that only fill a
// lane add exactly 0. The compiler may not
// reorder floating-point operations, so the result is the same bits whatever the vector
// width the code runs with: two SSE2 halves, or one AVX2 register in the clones that are
// chosen at run time on CPUs that have AVX2 or the x86-64-v4 set (AVX-512: the same
// 256-bit lanes, with mask registers and twice the vector registers; 3% faster on the
// benchmark machine, while sixteen lanes in 512-bit registers were 5% slower, the rotation
// of the runs' tails costing more than the wider arithmetic saves). No FMA is used: the
// file is built with -ffp-contract=off, so no clone fuses a multiply and an add, which
// would round differently.
using V8f = float __attribute__((vector_size(32)));
using V8i = std::int32_t __attribute__((vector_size(32)));
constexpr std::ptrdiff_t kLanes = 8;

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && \
    !defined(PCL_L1SKELETON_NO_KERNEL_CLONES)
#if __GNUC__ >= 11 // the first GCC that names the x86-64-v4 level
#define PCL_L1SKELETON_KERNEL_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "avx2", "default"), flatten))
#else
#define PCL_L1SKELETON_KERNEL_CLONES __attribute__((target_clones("avx2", "default"), flatten))
#endif
#else
#define PCL_L1SKELETON_KERNEL_CLONES
#endif

/** Lane l of the result is lane index[l] of v (index in 0-7): a permutation, so the values
 *  are moved, never changed. GCC has a variable shuffle builtin; clang (the sanitizer and
 *  fuzzing builds) has only constant shuffles, so there the lanes are picked one by one. */
template <typename V>
inline V
permuteLanes(const V& v, const V8i& index)
{
#if defined(__clang__)
  V r{};
  for (int l = 0; l < 8; ++l)
    r[l] = v[index[l] & 7];
  return r;
#else
  return __builtin_shuffle(v, index);
#endif
}

inline V8f
splat(float x)
{
  return V8f{} + x;
}

inline V8f
load8(const float* p)
{
  V8f v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline V8i
load8(const int* p)
{
  V8i v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/** negExp() on eight lanes, the same operations in the same order. */
inline V8f
negExp8(V8f t)
{
  V8f c = t > 0.0f ? t : splat(0.0f);
  c = c < 80.0f ? c : splat(80.0f);
  const V8i n = __builtin_convertvector(c * 1.44269504088896341f + 0.5f, V8i);
  const V8f fn = __builtin_convertvector(n, V8f);
  const V8f u = (fn * 0.693145751953125f - c) + fn * 1.42860676533018e-06f;
  V8f p = splat(1.0f / 720.0f);
  p = p * u + 1.0f / 120.0f;
  p = p * u + 1.0f / 24.0f;
  p = p * u + 1.0f / 6.0f;
  p = p * u + 0.5f;
  p = p * u + 1.0f;
  p = p * u + 1.0f;
  const V8i bits = (127 - n) * (std::int32_t{1} << 23);
  return p * (V8f)bits; // a vector cast reinterprets the bits
}

/** 1 / sqrt(x) for x > 0 (normal), within a few units in the last place: the classic
 *  estimate and three Newton steps, in plain arithmetic so that every lane is the same
 *  bits on every instruction set. (A vector square root and a division, also the same bits
 *  everywhere, made the noisy 100K torus 4% faster, but as new last bits of every weight
 *  they drew other skeletons, and at scan seed 0 the non-uniform helix and cube failed:
 *  neutral over 1536 report cases, yet not the same quality case by case.) */
inline V8f
inverseSqrt8(V8f x)
{
  const V8i i = 0x5f3759df - ((V8i)x >> 1);
  V8f y = (V8f)i;
  const V8f half = x * 0.5f;
  y = y * (1.5f - half * y * y);
  y = y * (1.5f - half * y * y);
  y = y * (1.5f - half * y * y);
  return y;
}

inline float
sumLanes(V8f v)
{
  return ((v[0] + v[4]) + (v[2] + v[6])) + ((v[1] + v[5]) + (v[3] + v[7]));
}

/** The n <= 8 entries from p, padded with pad (float or int lanes). */
template <typename T>
inline auto
loadTail(const T* p, std::ptrdiff_t n, T pad)
{
  T lane[kLanes];
  for (std::ptrdiff_t l = 0; l < kLanes; ++l)
    lane[l] = l < n ? p[l] : pad;
  return load8(lane);
}

// A padding entry lies so far away that its squared distance overflows: it is outside h,
// masked to 0 like any entry outside h.
constexpr float kFarAway = 3.0e38f;

struct AttractionLanes
{
  V8f sx{}, sy{}, sz{}, st{};

  template <bool L1>
  void
  add(V8f px, V8f py, V8f pz, V8f pw, const float q[3], float k, float g2, float h2)
  {
    V8f dx = px - q[0], dy = py - q[1], dz = pz - q[2];
    const V8f d2 = dx * dx + dy * dy + dz * dz;
    V8f a = negExp8(d2 * k) * pw;
    if (L1)
      a = a * inverseSqrt8(d2 > g2 ? d2 : splat(g2));
    a = d2 <= h2 ? a : splat(0.0f);
    // A masked entry may be so far away that its offset overflowed: 0 * inf would poison
    // the sums.
    dx = a > 0.0f ? dx : splat(0.0f);
    dy = a > 0.0f ? dy : splat(0.0f);
    dz = a > 0.0f ? dz : splat(0.0f);
    sx += a * dx;
    sy += a * dy;
    sz += a * dz;
    st += a;
  }
};

// The loops read the runs where they lie, eight entries at a time; the last entries of
// each run (fewer than eight) join the held ones, which are summed whenever there are eight,
// and the remainder is padded at the end. The lane of an entry thus depends only on the
// runs, never on the instruction set.
//
// The held entries stay in registers. A run's last entries are read as one vector (where
// eight entries exist from them; lane by lane only at the very end of the arrays) and
// rotated by the count held, so that their first lands on the first free lane: the lanes
// from the count on complete the held block, and those below it, the entries that did not
// fit, begin the next one. Rows of small cells through a surface patch hold few entries
// each, so this path is taken for most entries: the earlier buffer on the stack, filled
// lane by lane and read back as vectors, stalled on every store it read and cost a third
// of the attraction loop. The values moved, and so the sums, are the same. (Plain SSE2 has
// no variable shuffle, so a build without the AVX2 clone rotates lane by lane: there this is
// a quarter slower than the buffer was.)
//
// forEachBlock calls visit(fields, index) for every block of eight entries of the runs:
// NF float arrays of size entries (padded with pads[f]) and, when index is not null, an
// int array (padded with index_pad).
template <std::size_t NF, typename Visit>
inline void
forEachBlock(const float* const (&fields)[NF],
             const float (&pads)[NF],
             const int* index,
             int index_pad,
             std::size_t size,
             const UniformGrid::Run* runs,
             std::size_t num_runs,
             Visit&& visit)
{
  const V8i lane = {0, 1, 2, 3, 4, 5, 6, 7};
  const auto entries = static_cast<std::ptrdiff_t>(size);
  V8f held[NF] = {};
  V8i held_index{};
  std::int32_t count = 0; // entries held, 0-7
  V8f block[NF];
  for (std::size_t r = 0; r < num_runs; ++r) {
    auto j = static_cast<std::ptrdiff_t>(runs[r][0]);
    const auto end = static_cast<std::ptrdiff_t>(runs[r][1]);
    for (; j + kLanes <= end; j += kLanes) {
      for (std::size_t f = 0; f < NF; ++f)
        block[f] = load8(fields[f] + j);
      visit(block, index ? load8(index + j) : V8i{});
    }
    const auto rest = static_cast<std::int32_t>(end - j);
    if (rest <= 0)
      continue;
    // Lane l of the rotation holds the run's entry l - count (mod 8).
    const V8i rotate = (lane - count) & 7;
    const V8i fresh = lane >= count; // lanes the run's entries fill in the held block
    const bool whole = j + kLanes <= entries;
    for (std::size_t f = 0; f < NF; ++f) {
      const V8f tail = whole ? load8(fields[f] + j) : loadTail(fields[f] + j, rest, 0.0f);
      const V8f turned = permuteLanes(tail, rotate);
      block[f] = fresh ? turned : held[f];
      held[f] = turned;
    }
    V8i block_index{};
    if (index) {
      const V8i tail = whole ? load8(index + j) : loadTail(index + j, rest, 0);
      const V8i turned = permuteLanes(tail, rotate);
      block_index = fresh ? turned : held_index;
      held_index = turned;
    }
    count += rest;
    if (count >= kLanes) {
      visit(block, block_index); // eight held: the rotation's low lanes are the next ones
      count -= kLanes;
    }
    else {
      for (std::size_t f = 0; f < NF; ++f)
        held[f] = block[f];
      held_index = block_index;
    }
  }
  if (count > 0) {
    const V8i kept = lane < count;
    for (std::size_t f = 0; f < NF; ++f)
      block[f] = kept ? held[f] : splat(pads[f]);
    visit(block, kept ? held_index : V8i{} + index_pad);
  }
}

template <bool L1>
PCL_L1SKELETON_KERNEL_CLONES void
attractionLoop(const float* px, const float* py, const float* pz, const float* pw,
               std::size_t size, const UniformGrid::Run* runs, std::size_t num_runs, const float q[3], float k,
               float g2, float h2, float out[4])
{
  AttractionLanes s;
  const float* const fields[4] = {px, py, pz, pw};
  const float pads[4] = {kFarAway, kFarAway, kFarAway, 0.0f};
  forEachBlock(fields, pads, nullptr, 0, size, runs, num_runs, [&](const V8f (&v)[4], V8i) {
    s.add<L1>(v[0], v[1], v[2], v[3], q, k, g2, h2);
  });
  out[0] = sumLanes(s.sx);
  out[1] = sumLanes(s.sy);
  out[2] = sumLanes(s.sz);
  out[3] = sumLanes(s.st);
}

struct SampleLanes
{
  V8f cxx{}, cxy{}, cxz{}, cyy{}, cyz{}, czz{};
  V8f ox{}, oy{}, oz{}, ot{};
  V8i c{};

  void
  add(V8f px, V8f py, V8f pz, V8i idx, const float q[3], int skip, float k, float g2, float h2)
  {
    V8f dx = q[0] - px, dy = q[1] - py, dz = q[2] - pz;
    const V8f d2 = dx * dx + dy * dy + dz * dz;
    // theta(h) = exp(-4) is far above zero, so t > 0 exactly for the entries that count.
    V8f t = negExp8(d2 * k);
    t = d2 <= h2 ? t : splat(0.0f);
    t = idx != skip ? t : splat(0.0f);
    dx = t > 0.0f ? dx : splat(0.0f); // as in attraction: no 0 * inf
    dy = t > 0.0f ? dy : splat(0.0f);
    dz = t > 0.0f ? dz : splat(0.0f);
    const V8f b = t / (d2 > g2 ? d2 : splat(g2));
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
    c += t > 0.0f ? V8i{} + 1 : V8i{};
  }
};

// d = x - x_i', as in repulsionTerm() and computeDirectionality(); out: the covariance
// xx xy xz yy yz zz, the repulsion offset and total; count: the entries within h.
PCL_L1SKELETON_KERNEL_CLONES void
sampleLoop(const float* px, const float* py, const float* pz, const int* idx,
           std::size_t size, const UniformGrid::Run* runs, std::size_t num_runs, const float q[3], int skip,
           float k, float g2, float h2, float out[10], int* count)
{
  SampleLanes s;
  const float* const fields[3] = {px, py, pz};
  const float pads[3] = {kFarAway, kFarAway, kFarAway};
  forEachBlock(fields, pads, idx, skip, size, runs, num_runs, [&](const V8f (&v)[3], V8i index) {
    s.add(v[0], v[1], v[2], index, q, skip, k, g2, h2);
  });
  out[0] = sumLanes(s.cxx);
  out[1] = sumLanes(s.cxy);
  out[2] = sumLanes(s.cxz);
  out[3] = sumLanes(s.cyy);
  out[4] = sumLanes(s.cyz);
  out[5] = sumLanes(s.czz);
  out[6] = sumLanes(s.ox);
  out[7] = sumLanes(s.oy);
  out[8] = sumLanes(s.oz);
  out[9] = sumLanes(s.ot);
  int c = 0;
  for (std::ptrdiff_t l = 0; l < kLanes; ++l)
    c += s.c[l];
  *count = c;
}

// sum theta(|d|) over the entries within h (the query's own entry, d = 0, adds exactly 1).
PCL_L1SKELETON_KERNEL_CLONES float
thetaLoop(const float* px, const float* py, const float* pz, std::size_t size,
          const UniformGrid::Run* runs,
          std::size_t num_runs, const float q[3], float k, float h2)
{
  V8f sum{};
  const float* const fields[3] = {px, py, pz};
  const float pads[3] = {kFarAway, kFarAway, kFarAway};
  forEachBlock(fields, pads, nullptr, 0, size, runs, num_runs, [&](const V8f (&v)[3], V8i) {
    const V8f dx = v[0] - q[0], dy = v[1] - q[1], dz = v[2] - q[2];
    const V8f d2 = dx * dx + dy * dy + dz * dz;
    const V8f t = negExp8(d2 * k);
    sum += d2 <= h2 ? t : splat(0.0f);
  });
  return sumLanes(sum);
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
  float sums[4];
  attractionLoop<L1>(c.x(), c.y(), c.z(), c.w(), c.size(), runs.data(), runs.size(), q.q, q.k, q.g2, q.h2,
                     sums);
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
  float sums[10];
  int count = 0;
  sampleLoop(samples.x(), samples.y(), samples.z(), samples.index(), samples.size(), runs.data(), runs.size(),
             q.q, skip, q.k, q.g2, q.h2, sums, &count);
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

double
packedThetaSum(const PackedCloud& cloud,
               const std::vector<UniformGrid::Run>& runs,
               const Eigen::Vector3d& x,
               double h)
{
  const Query q = makeQuery(cloud, x, h);
  return thetaLoop(cloud.x(), cloud.y(), cloud.z(), cloud.size(), runs.data(), runs.size(), q.q, q.k, q.h2);
}

} // namespace l1skeleton
} // namespace pcl
