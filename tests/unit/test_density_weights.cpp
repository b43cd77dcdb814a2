/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Density weights of Section 4.3 against a naive double loop over all point pairs (within
 * the rounding of single precision), their independence of the thread count; the
 * outlier-safe weights
 * against their piecewise formula (continuity at d_ref, the median, scaling).
 */
#include <pcl_l1skeleton/contraction/density_weights.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using pcl::l1skeleton::computeDensities;
using pcl::l1skeleton::computeDensityWeights;
using pcl::l1skeleton::outlierSafeWeights;
using pcl::l1skeleton::Points;
using unit::Random;

// d_j = 1 + sum over j' != j with |q_j - q_j'| <= h_d of exp(-r^2 / (h_d/2)^2), written out.
std::vector<double>
naiveDensities(const Points& q, double h_d)
{
  std::vector<double> d(q.size(), 1.0);
  for (std::size_t j = 0; j < q.size(); ++j)
    for (std::size_t k = 0; k < q.size(); ++k) {
      if (k == j)
        continue;
      const double r = (q[j] - q[k]).norm();
      if (r <= h_d)
        d[j] += std::exp(-(r * r) / ((h_d / 2.0) * (h_d / 2.0)));
    }
  return d;
}

// The densities are summed in single precision from coordinates rounded to 2^-24 of the
// cloud's extent: a term theta(r) moves by at most 1.72 / h_d times the error of r (the
// largest slope of theta), which bounds the relative error of d_j by a few 1e-7 times
// extent / h_d.
double
tolerance(const Points& q, double h_d)
{
  Eigen::Vector3d lo = q[0], hi = q[0];
  for (const auto& p : q) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return 1e-6 * std::max(1.0, (hi - lo).maxCoeff() / h_d);
}

// A cloud of uneven density: a dense cluster, a sparse box and a few isolated points.
Points
unevenCloud(std::size_t n, std::uint64_t seed)
{
  Random rng(seed);
  Points p;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 3 == 0)
      p.push_back(Eigen::Vector3d(0.2, 0.2, 0.2) + 0.05 * rng.inBox(-1.0, 1.0));
    else
      p.push_back(rng.inBox(0.0, 1.0));
  }
  p.push_back({5, 5, 5});
  p.push_back({-3, 0, 0});
  return p;
}

TEST(DensityWeights, DensitiesMatchTheNaiveDoubleLoop)
{
  for (const std::size_t n : {2u, 40u, 400u, 1100u})
    for (const std::uint64_t seed : {1u, 2u})
      for (const double h_d : {0.01, 0.08, 0.3}) {
        const Points q = unevenCloud(n, seed);
        const std::vector<double> expected = naiveDensities(q, h_d);
        const std::vector<double> d = computeDensities(q, h_d, 1);
        const std::vector<double> w = computeDensityWeights(q, h_d, 1);
        const double tol = tolerance(q, h_d);
        ASSERT_EQ(d.size(), q.size());
        ASSERT_EQ(w.size(), q.size());
        for (std::size_t j = 0; j < q.size(); ++j) {
          ASSERT_NEAR(d[j], expected[j], tol * expected[j]) << "point " << j;
          EXPECT_DOUBLE_EQ(w[j], 1.0 / d[j]);
          EXPECT_GT(w[j], 0.0);
          EXPECT_LE(w[j], 1.0);
        }
        // The isolated points have no neighbour: d = 1, weight 1.
        EXPECT_EQ(d[q.size() - 1], 1.0);
        EXPECT_EQ(d[q.size() - 2], 1.0);
      }
}

TEST(DensityWeights, CoincidentPointsCountEachOtherButNotThemselves)
{
  // Three copies of one point and a lone point: each copy has two neighbours at r = 0.
  const Points q = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  const std::vector<double> d = computeDensities(q, 0.5, 1);
  EXPECT_DOUBLE_EQ(d[0], 3.0);
  EXPECT_DOUBLE_EQ(d[1], 3.0);
  EXPECT_DOUBLE_EQ(d[2], 3.0);
  EXPECT_DOUBLE_EQ(d[3], 1.0);
  // A neighbour exactly at h_d is inside (inclusive radius) with theta = exp(-4).
  const Points pair = {{0, 0, 0}, {0.5, 0, 0}};
  const std::vector<double> dp = computeDensities(pair, 0.5, 1);
  EXPECT_NEAR(dp[0], 1.0 + std::exp(-4.0), 1e-6);
  EXPECT_NEAR(dp[1], 1.0 + std::exp(-4.0), 1e-6);
  EXPECT_TRUE(computeDensities({}, 0.5, 1).empty());
  // A non-finite point has no neighbour and is no one's.
  const Points with_nan = {{0, 0, 0}, {0.1, 0, 0}, {std::nan(""), 0, 0}};
  const std::vector<double> dn = computeDensities(with_nan, 0.5, 1);
  EXPECT_NEAR(dn[0], 1.0 + std::exp(-0.16), 1e-6);
  EXPECT_EQ(dn[2], 1.0);
}

TEST(DensityWeights, ResultDoesNotDependOnThreads)
{
  // Above the size at which the loop runs in parallel.
  const Points q = unevenCloud(1500, 7);
  const std::vector<double> one = computeDensities(q, 0.05, 1);
  for (const int threads : {2, 4, 0})
    EXPECT_EQ(computeDensities(q, 0.05, threads), one) << threads << " threads";
}

// The piecewise formula of the header, with the median of an odd-sized list.
std::vector<double>
expectedSafeWeights(const std::vector<double>& d, double floor_ratio)
{
  std::vector<double> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  const double ref = sorted[sorted.size() / 2] / floor_ratio;
  std::vector<double> w;
  for (const double v : d)
    w.push_back(v >= ref ? 1.0 / v : v / (ref * ref));
  return w;
}

TEST(DensityWeights, OutlierSafeWeightsFollowThePiecewiseFormula)
{
  for (const std::uint64_t seed : {1u, 2u, 3u})
    for (const std::size_t n : {1u, 3u, 51u, 999u})
      for (const double ratio : {1.5, 4.0, 10.0}) {
        Random rng(seed);
        std::vector<double> d;
        for (std::size_t j = 0; j < n; ++j)
          d.push_back(1.0 + (j % 5 == 0 ? rng.uniform(0.0, 2.0) : rng.uniform(10.0, 60.0)));
        const std::vector<double> w = outlierSafeWeights(d, ratio);
        const std::vector<double> expected = expectedSafeWeights(d, ratio);
        ASSERT_EQ(w.size(), d.size());
        for (std::size_t j = 0; j < n; ++j)
          ASSERT_DOUBLE_EQ(w[j], expected[j]) << "density " << d[j];
      }
  EXPECT_TRUE(outlierSafeWeights({}, 4.0).empty());
}

TEST(DensityWeights, OutlierSafeWeightsAreContinuousAndPeakAtTheReference)
{
  // Median 40, floor ratio 4: d_ref = 10. The weight rises as d / d_ref^2 up to 1 / d_ref
  // and falls as 1 / d beyond.
  const double ref = 10.0;
  std::vector<double> d = {40.0, 40.0, 40.0, 40.0, 40.0, 60.0, 70.0, 80.0, 90.0};
  const std::vector<double> probes = {1.0, 5.0, ref * (1 - 1e-9), ref, ref * (1 + 1e-9), 20.0, 35.0};
  d.insert(d.end(), probes.begin(), probes.end());
  // 16 values: add one above the median to keep the median at 40 with an odd count.
  d.push_back(100.0);
  const std::vector<double> w = outlierSafeWeights(d, 4.0);
  const std::size_t first = 9;
  EXPECT_DOUBLE_EQ(w[first + 0], 1.0 / 100.0);
  EXPECT_DOUBLE_EQ(w[first + 1], 5.0 / 100.0);
  // Continuity at d_ref: both sides tend to 1 / d_ref.
  EXPECT_NEAR(w[first + 2], 1.0 / ref, 1e-9);
  EXPECT_DOUBLE_EQ(w[first + 3], 1.0 / ref);
  EXPECT_NEAR(w[first + 4], 1.0 / ref, 1e-9);
  // Rising below the reference, falling above, the peak at it.
  for (std::size_t k = 1; k < probes.size(); ++k) {
    if (probes[k] <= ref) {
      EXPECT_GT(w[first + k], w[first + k - 1]);
    }
    else if (probes[k - 1] >= ref) {
      EXPECT_LT(w[first + k], w[first + k - 1]);
    }
  }
  for (const double v : w)
    EXPECT_LE(v, 1.0 / ref + 1e-15);
  // Above d_ref the paper's weight 1 / d is kept unchanged.
  EXPECT_DOUBLE_EQ(w[0], 1.0 / 40.0);
  EXPECT_DOUBLE_EQ(w[first + 5], 1.0 / 20.0);
}

TEST(DensityWeights, OutlierSafeWeightsDependOnTheMedianOnly)
{
  Random rng(5);
  std::vector<double> d;
  for (int j = 0; j < 101; ++j)
    d.push_back(rng.uniform(1.0, 50.0));
  const std::vector<double> w = outlierSafeWeights(d, 3.0);
  // Order does not matter: a permutation permutes the weights.
  std::vector<std::size_t> perm(d.size());
  for (std::size_t j = 0; j < perm.size(); ++j)
    perm[j] = (j * 37) % perm.size();
  std::vector<double> dp;
  for (const auto j : perm)
    dp.push_back(d[j]);
  const std::vector<double> wp = outlierSafeWeights(dp, 3.0);
  for (std::size_t k = 0; k < perm.size(); ++k)
    EXPECT_DOUBLE_EQ(wp[k], w[perm[k]]);
  // Scaling every density by c scales d_ref by c and every weight by 1 / c.
  std::vector<double> scaled = d;
  for (auto& v : scaled)
    v *= 8.0;
  const std::vector<double> ws = outlierSafeWeights(scaled, 3.0);
  for (std::size_t j = 0; j < d.size(); ++j)
    EXPECT_NEAR(ws[j], w[j] / 8.0, 1e-15);
  // Moving values below the median further down (keeping them below) leaves the median,
  // so the weights of the others do not change.
  std::vector<double> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[50];
  std::vector<double> lowered = d;
  for (auto& v : lowered)
    if (v < median)
      v *= 0.5;
  const std::vector<double> wl = outlierSafeWeights(lowered, 3.0);
  for (std::size_t j = 0; j < d.size(); ++j)
    if (d[j] >= median) {
      EXPECT_DOUBLE_EQ(wl[j], w[j]);
    }
}

} // namespace
