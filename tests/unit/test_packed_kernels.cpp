/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * The single-precision loops of the contraction against their double-precision references:
 * negExp() against std::exp, packedAttraction() against attractionTerm(),
 * packedSampleSums() against repulsionTerm() and computeDirectionality(), all over
 * brute-force neighbourhoods, and UniformGrid::radiusRuns() against the ball it covers.
 */
#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/contraction/contraction_step.h>
#include <pcl_l1skeleton/contraction/directionality.h>
#include <pcl_l1skeleton/contraction/kernel.h>
#include <pcl_l1skeleton/contraction/packed_cloud.h>
#include <pcl_l1skeleton/contraction/packed_kernels.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <vector>

namespace
{
using pcl::l1skeleton::AttractionWeight;
using pcl::l1skeleton::PackedCloud;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::UniformGrid;
using unit::Random;

// Brute force: indices within radius of x (except skip), in index order, and their d^2.
void
bruteBall(const Points& p, const Eigen::Vector3d& x, double radius, int skip, std::vector<int>& idx,
          std::vector<double>& d2)
{
  idx.clear();
  d2.clear();
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double d = (p[j] - x).squaredNorm();
    if (d <= radius * radius && static_cast<int>(j) != skip) {
      idx.push_back(static_cast<int>(j));
      d2.push_back(d);
    }
  }
}

// A cloud with a far offset, so that the packed coordinates must be relative to be exact.
Points
offsetCloud(std::size_t n, std::uint64_t seed)
{
  Random rng(seed);
  Points p;
  for (std::size_t i = 0; i < n; ++i)
    p.push_back(Eigen::Vector3d(1000.0, -2000.0, 500.0) + rng.inBox(-1.0, 1.0));
  return p;
}

TEST(PackedKernels, NegExpMatchesStdExp)
{
  double worst = 0.0;
  for (double t = 0.0; t <= 80.0; t += 0.0013) {
    const double got = pcl::l1skeleton::negExp(static_cast<float>(t));
    const double want = std::exp(-static_cast<double>(static_cast<float>(t)));
    worst = std::max(worst, std::abs(got / want - 1.0));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(pcl::l1skeleton::negExp(0.0f), 1.0f);
  // Beyond the clamp it stays a tiny positive number, never zero, NaN or infinity.
  EXPECT_GT(pcl::l1skeleton::negExp(1e30f), 0.0f);
  EXPECT_LT(pcl::l1skeleton::negExp(1e30f), 1e-30f);
}

TEST(PackedKernels, RunsCoverTheBallInGridOrder)
{
  const Points p = offsetCloud(3000, 1);
  UniformGrid grid;
  grid.build(p, 0.07);
  Random rng(2);
  std::vector<UniformGrid::Run> runs;
  std::vector<int> idx, want;
  std::vector<double> d2, wd2;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d x = p[rng.index(p.size())] + 0.1 * rng.inBox(-1.0, 1.0);
    const double r = rng.uniform(0.05, 0.6);
    grid.radiusRuns(x, r, runs);
    // Runs ascend and do not overlap.
    for (std::size_t k = 0; k < runs.size(); ++k) {
      EXPECT_LT(runs[k][0], runs[k][1]);
      if (k > 0) {
        EXPECT_LE(runs[k - 1][1], runs[k][0]);
      }
    }
    // Filtering the runs by distance gives radiusSearch(), in its order.
    idx.clear();
    for (const auto& run : runs)
      for (std::uint32_t e = run[0]; e < run[1]; ++e) {
        const int j = grid.sortedIndices()[e];
        if ((p[static_cast<std::size_t>(j)] - x).squaredNorm() <= r * r)
          idx.push_back(j);
      }
    grid.radiusSearch(x, r, want, wd2);
    EXPECT_EQ(idx, want);
    bruteBall(p, x, r, -1, want, wd2);
    EXPECT_EQ(std::set<int>(idx.begin(), idx.end()), std::set<int>(want.begin(), want.end()));
  }
}

TEST(PackedKernels, AttractionMatchesTheReference)
{
  const Points p = offsetCloud(4000, 3);
  Random rng(4);
  std::vector<double> w(p.size());
  for (auto& v : w)
    v = rng.uniform(0.1, 3.0);
  PackedCloud packed;
  std::vector<UniformGrid::Run> runs;
  std::vector<int> idx;
  std::vector<double> d2;
  for (const auto kind : {AttractionWeight::L1Median, AttractionWeight::GaussianMean})
    for (const bool weighted : {true, false}) {
      packed.build(p, weighted ? w : std::vector<double>{}, 0.05);
      for (int trial = 0; trial < 40; ++trial) {
        const double h = rng.uniform(0.1, 0.5);
        const Eigen::Vector3d x = p[rng.index(p.size())] + 0.05 * rng.inBox(-1.0, 1.0);
        // A larger query, as the contraction's margin makes: the kernel drops what lies beyond h.
        packed.grid().radiusRuns(x, 1.3 * h, runs);
        const auto got = pcl::l1skeleton::packedAttraction(packed, runs, x, h, kind);
        bruteBall(p, x, h, -1, idx, d2);
        double total = 0.0;
        const Eigen::Vector3d want = pcl::l1skeleton::attractionTerm(
            x, p, weighted ? w : std::vector<double>{}, idx, d2, h, kind, &total);
        ASSERT_GT(total, 0.0);
        EXPECT_NEAR(got.total / total, 1.0, 1e-5);
        EXPECT_LT((x + got.offset / got.total - want).norm(), 1e-5 * h) << trial;
      }
    }
}

// The vector loops define their result exactly: entry m of the order below goes to lane
// m % 8, the last lanes are padded with far entries that add 0, no FMA, and the lanes are
// added in a fixed order. A scalar emulation of that order must give the same bits, on
// whatever instruction set the loops were dispatched to (x86-64-v4, AVX2 or SSE2): so no vector
// width, compiler reordering or contraction can change a skeleton.
namespace lanes
{
constexpr int kLanes = 8;
constexpr float kFar = 3.0e38f;

float
inverseSqrt(float x)
{
  std::int32_t i;
  std::memcpy(&i, &x, sizeof i);
  i = 0x5f3759df - (i >> 1);
  float y;
  std::memcpy(&y, &i, sizeof y);
  const float half = x * 0.5f;
  for (int step = 0; step < 3; ++step)
    y = y * (1.5f - half * y * y);
  return y;
}

float
sum(const float (&v)[kLanes])
{
  return ((v[0] + v[4]) + (v[2] + v[6])) + ((v[1] + v[5]) + (v[3] + v[7]));
}

struct Entries
{
  std::vector<float> x, y, z, w;
  std::vector<int> index;
};

// The entries in the order the loops put them in lanes: each run's blocks of eight where
// they lie, the rest of each run held in a buffer that becomes a block whenever it holds
// eight, and the buffer's remainder padded at the end.
Entries
gather(const PackedCloud& c, const std::vector<UniformGrid::Run>& runs, int pad_index)
{
  Entries e, held;
  const auto push = [&c](Entries& to, std::uint32_t k) {
    to.x.push_back(c.x()[k]);
    to.y.push_back(c.y()[k]);
    to.z.push_back(c.z()[k]);
    to.w.push_back(c.w()[k]);
    to.index.push_back(c.index()[k]);
  };
  const auto moveBlock = [&e, &held]() {
    for (int l = 0; l < kLanes; ++l) {
      e.x.push_back(held.x[l]);
      e.y.push_back(held.y[l]);
      e.z.push_back(held.z[l]);
      e.w.push_back(held.w[l]);
      e.index.push_back(held.index[l]);
    }
    for (auto* v : {&held.x, &held.y, &held.z, &held.w})
      v->erase(v->begin(), v->begin() + kLanes);
    held.index.erase(held.index.begin(), held.index.begin() + kLanes);
  };
  for (const auto& run : runs) {
    std::uint32_t k = run[0];
    for (; k + kLanes <= run[1]; k += kLanes)
      for (int l = 0; l < kLanes; ++l)
        push(e, k + static_cast<std::uint32_t>(l));
    for (; k < run[1]; ++k)
      push(held, k);
    if (held.x.size() >= static_cast<std::size_t>(kLanes))
      moveBlock();
  }
  for (std::size_t l = 0; l < held.x.size(); ++l) {
    e.x.push_back(held.x[l]);
    e.y.push_back(held.y[l]);
    e.z.push_back(held.z[l]);
    e.w.push_back(held.w[l]);
    e.index.push_back(held.index[l]);
  }
  while (e.x.size() % kLanes != 0) {
    e.x.push_back(kFar);
    e.y.push_back(kFar);
    e.z.push_back(kFar);
    e.w.push_back(0.0f);
    e.index.push_back(pad_index);
  }
  return e;
}

struct Query
{
  float q[3], k, g2, h2;
};

Query
query(const PackedCloud& c, const Eigen::Vector3d& x, double h_true)
{
  const Eigen::Vector3d r = (x - c.origin()) / c.scale();
  const double h = h_true / c.scale();
  const float g = static_cast<float>(pcl::l1skeleton::kMinDistanceRatio * h);
  return {{static_cast<float>(r.x()), static_cast<float>(r.y()), static_cast<float>(r.z())},
          static_cast<float>(4.0 / (h * h)),
          g * g,
          static_cast<float>(h * h)};
}
} // namespace lanes

TEST(PackedKernels, VectorLoopsGiveTheBitsOfTheirLaneOrder)
{
  const Points p = offsetCloud(3000, 13);
  Random rng(14);
  std::vector<double> w(p.size());
  for (auto& v : w)
    v = rng.uniform(0.1, 3.0);
  PackedCloud packed;
  packed.build(p, w, 0.05);
  std::vector<UniformGrid::Run> runs;
  for (int trial = 0; trial < 30; ++trial) {
    const double h = rng.uniform(0.2, 0.6);
    // Trial 0 sits on the last entry of the arrays: its run ends there, so its last entries
    // cannot be read as one vector (the lane-by-lane path).
    const int skip = trial == 0 ? packed.index()[packed.size() - 1] : static_cast<int>(rng.index(p.size()));
    const Eigen::Vector3d x = p[static_cast<std::size_t>(skip)] + (trial == 0 ? 0.0 : 0.05) * rng.inBox(-1.0, 1.0);
    packed.grid().radiusRuns(x, 1.2 * h, runs);
    const lanes::Query q = lanes::query(packed, x, h);
    const lanes::Entries e = lanes::gather(packed, runs, skip);
    ASSERT_GT(e.x.size(), 8u);

    // Attraction, both weights.
    for (const auto kind : {AttractionWeight::L1Median, AttractionWeight::GaussianMean}) {
      const bool l1 = kind == AttractionWeight::L1Median;
      float sx[8] = {}, sy[8] = {}, sz[8] = {}, st[8] = {};
      for (std::size_t m = 0; m < e.x.size(); ++m) {
        const std::size_t l = m % 8;
        float dx = e.x[m] - q.q[0], dy = e.y[m] - q.q[1], dz = e.z[m] - q.q[2];
        const float d2 = dx * dx + dy * dy + dz * dz;
        float a = pcl::l1skeleton::negExp(d2 * q.k) * e.w[m];
        if (l1)
          a = a * lanes::inverseSqrt(d2 > q.g2 ? d2 : q.g2);
        a = d2 <= q.h2 ? a : 0.0f;
        dx = a > 0.0f ? dx : 0.0f;
        dy = a > 0.0f ? dy : 0.0f;
        dz = a > 0.0f ? dz : 0.0f;
        sx[l] += a * dx;
        sy[l] += a * dy;
        sz[l] += a * dz;
        st[l] += a;
      }
      const double s = packed.scale();
      const auto got = pcl::l1skeleton::packedAttraction(packed, runs, x, h, kind);
      EXPECT_EQ(got.offset.x(), lanes::sum(sx) * (l1 ? 1.0 : s)) << trial;
      EXPECT_EQ(got.offset.y(), lanes::sum(sy) * (l1 ? 1.0 : s)) << trial;
      EXPECT_EQ(got.offset.z(), lanes::sum(sz) * (l1 ? 1.0 : s)) << trial;
      EXPECT_EQ(got.total, lanes::sum(st) / (l1 ? s : 1.0)) << trial;
    }

    // Sample sums: covariance, repulsion and count.
    float c[10][8] = {};
    int count = 0;
    for (std::size_t m = 0; m < e.x.size(); ++m) {
      const std::size_t l = m % 8;
      float dx = q.q[0] - e.x[m], dy = q.q[1] - e.y[m], dz = q.q[2] - e.z[m];
      const float d2 = dx * dx + dy * dy + dz * dz;
      float t = pcl::l1skeleton::negExp(d2 * q.k);
      t = d2 <= q.h2 ? t : 0.0f;
      t = e.index[m] != skip ? t : 0.0f;
      dx = t > 0.0f ? dx : 0.0f;
      dy = t > 0.0f ? dy : 0.0f;
      dz = t > 0.0f ? dz : 0.0f;
      const float b = t / (d2 > q.g2 ? d2 : q.g2);
      const float terms[10] = {t * dx * dx, t * dx * dy, t * dx * dz, t * dy * dy, t * dy * dz,
                               t * dz * dz, b * dx,      b * dy,      b * dz,      b};
      for (int v = 0; v < 10; ++v)
        c[v][l] += terms[v];
      count += t > 0.0f ? 1 : 0;
    }
    const double s = packed.scale();
    const auto got = pcl::l1skeleton::packedSampleSums(packed, runs, x, skip, h);
    const int order[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(got.covariance(r, k), lanes::sum(c[order[r][k]]) * (s * s)) << trial;
    EXPECT_EQ(got.offset.x(), lanes::sum(c[6]) / s) << trial;
    EXPECT_EQ(got.offset.y(), lanes::sum(c[7]) / s) << trial;
    EXPECT_EQ(got.offset.z(), lanes::sum(c[8]) / s) << trial;
    EXPECT_EQ(got.total, lanes::sum(c[9]) / (s * s)) << trial;
    EXPECT_EQ(got.neighbors, count) << trial;
  }
}

TEST(PackedKernels, SampleSumsMatchTheReferences)
{
  // Samples clustered along a curve (as contracted samples are), plus a coincident pair.
  Random rng(5);
  Points s;
  for (int i = 0; i < 1500; ++i) {
    const double t = rng.uniform(0.0, 3.0);
    s.push_back(Eigen::Vector3d(-300.0 + t, 0.2 * std::sin(2.0 * t), 40.0) + 0.02 * rng.inBox(-1.0, 1.0));
  }
  s.push_back(s[10]);
  PackedCloud packed;
  packed.build(s, {}, 0.1);
  std::vector<UniformGrid::Run> runs;
  std::vector<int> idx;
  std::vector<double> d2;
  for (int trial = 0; trial < 60; ++trial) {
    const int i = trial == 0 ? 10 : static_cast<int>(rng.index(s.size()));
    const Eigen::Vector3d& x = s[static_cast<std::size_t>(i)];
    const double h = rng.uniform(0.05, 0.4);
    packed.grid().radiusRuns(x, h, runs);
    const auto got = pcl::l1skeleton::packedSampleSums(packed, runs, x, i, h);
    bruteBall(s, x, h, i, idx, d2);
    EXPECT_EQ(got.neighbors, static_cast<int>(idx.size()));
    const auto want_dir = pcl::l1skeleton::computeDirectionality(x, s, idx, h);
    const auto got_dir = pcl::l1skeleton::directionalityFromCovariance(got.covariance, got.neighbors, h);
    EXPECT_NEAR(got_dir.sigma, want_dir.sigma, 1e-4) << trial;
    const Eigen::Vector3d want_rep = pcl::l1skeleton::repulsionTerm(x, s, idx, h);
    ASSERT_GT(got.total, 0.0);
    EXPECT_LT((got.offset / got.total - want_rep).norm(), 1e-4 * h) << trial;
  }
}

TEST(PackedKernels, SumsScaleExactlyWithPowersOfTwo)
{
  // The stored floats of a cloud scaled by 2^e are those of the cloud: the sums come out
  // scaled exactly, even where squared distances leave float's range (2^100: 1e60).
  const Points p = offsetCloud(2000, 6);
  PackedCloud base;
  base.build(p, {}, 0.05);
  std::vector<UniformGrid::Run> runs, scaled_runs;
  for (const int e : {-40, 3, 100}) {
    const double s = std::ldexp(1.0, e);
    Points q;
    for (const auto& x : p)
      q.push_back(x * s);
    PackedCloud scaled;
    scaled.build(q, {}, 0.05 * s);
    for (std::size_t i = 0; i < p.size(); i += 97) {
      const double h = 0.3;
      base.grid().radiusRuns(p[i], h, runs);
      scaled.grid().radiusRuns(q[i], h * s, scaled_runs);
      for (const auto kind : {AttractionWeight::L1Median, AttractionWeight::GaussianMean}) {
        const auto a = pcl::l1skeleton::packedAttraction(base, runs, p[i], h, kind);
        const auto b = pcl::l1skeleton::packedAttraction(scaled, scaled_runs, q[i], h * s, kind);
        EXPECT_EQ(b.offset / b.total, s * (a.offset / a.total)) << e;
      }
      const auto a = pcl::l1skeleton::packedSampleSums(base, runs, p[i], static_cast<int>(i), h);
      const auto b =
          pcl::l1skeleton::packedSampleSums(scaled, scaled_runs, q[i], static_cast<int>(i), h * s);
      EXPECT_EQ(b.neighbors, a.neighbors);
      EXPECT_EQ(b.covariance, a.covariance * (s * s)) << e;
      EXPECT_EQ(b.offset / b.total, s * (a.offset / a.total)) << e;
    }
  }
}

} // namespace
