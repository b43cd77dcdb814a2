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
#include <pcl_l1skeleton/contraction/packed_cloud.h>
#include <pcl_l1skeleton/contraction/packed_kernels.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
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
