/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * unseenFraction on a straight truth whose tube is scanned over part of its length only:
 * the fraction follows from where the balls around the centerline stop reaching the
 * scanned surface; stray points, an empty scan, a degenerate truth and bad options.
 */
#include <pcl_l1skeleton/evaluation/truth_observability.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{
using pcl::CurveSkeleton;
using pcl::l1skeleton::evaluation::ObservabilityOptions;
using pcl::l1skeleton::evaluation::unseenFraction;

constexpr double kPi = 3.14159265358979323846;
constexpr float kRadius = 0.1f;

// The true centerline: from the origin to (2, 0, 0), radius 0.1.
CurveSkeleton
straightTruth()
{
  CurveSkeleton t;
  t.nodes.push_back(pcl::PointXYZ(0.0f, 0.0f, 0.0f));
  t.nodes.push_back(pcl::PointXYZ(2.0f, 0.0f, 0.0f));
  pcl::Vertices e;
  e.vertices = {0, 1};
  t.edges.push_back(e);
  t.node_radius = {kRadius, kRadius};
  return t;
}

// The tube's surface from x = 0 to x_end, densely (every default ball holds dozens).
pcl::PointCloud<pcl::PointXYZ>
scannedUpTo(double x_end)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const int n = static_cast<int>(20000 * x_end);
  for (int i = 0; i < n; ++i) {
    const double x = x_end * unit(rng), phi = 2.0 * kPi * unit(rng);
    cloud.push_back(pcl::PointXYZ(static_cast<float>(x), static_cast<float>(kRadius * std::cos(phi)),
                                  static_cast<float>(kRadius * std::sin(phi))));
  }
  return cloud;
}

// A centerline point at x sees the surface points within 1.5 radii: those within
// sqrt(1.5^2 - 1) radii along the axis. Scanned up to x_end, the truth is seen up to
// x_end plus that, and the rest of its length 2 is unseen.
double
expectedUnseen(double x_end)
{
  const double reach = std::sqrt(1.5 * 1.5 - 1.0) * kRadius;
  return (2.0 - (x_end + reach)) / 2.0;
}

TEST(UnseenFraction, ThePartOfTheCenterlineTheScanDoesNotReach)
{
  // Samples a quarter radius (0.025) apart: the end of the seen part is found within one
  // sample, 0.0125 of the length 2.
  EXPECT_NEAR(unseenFraction(straightTruth(), scannedUpTo(1.5)), expectedUnseen(1.5), 0.0125);
  EXPECT_NEAR(unseenFraction(straightTruth(), scannedUpTo(0.5)), expectedUnseen(0.5), 0.0125);
  EXPECT_DOUBLE_EQ(unseenFraction(straightTruth(), scannedUpTo(2.0)), 0.0);
}

TEST(UnseenFraction, TwoStrayPointsDoNotSeeATube)
{
  pcl::PointCloud<pcl::PointXYZ> cloud = scannedUpTo(1.0);
  cloud.push_back(pcl::PointXYZ(1.8f, 0.0f, kRadius));
  cloud.push_back(pcl::PointXYZ(1.8f, kRadius, 0.0f));
  EXPECT_NEAR(unseenFraction(straightTruth(), cloud), expectedUnseen(1.0), 0.0125);
  ObservabilityOptions one;
  one.min_points = 1; // then they do: a stretch of 2 x 0.112 around x = 1.8 (two ends)
  EXPECT_NEAR(unseenFraction(straightTruth(), cloud, one),
              expectedUnseen(1.0) - std::sqrt(1.25) * kRadius, 0.0375);
  EXPECT_LT(unseenFraction(straightTruth(), cloud, one), expectedUnseen(1.0) - 0.08);
}

TEST(UnseenFraction, EmptyScanDegenerateTruthAndBadOptions)
{
  const pcl::PointCloud<pcl::PointXYZ> none;
  EXPECT_DOUBLE_EQ(unseenFraction(straightTruth(), none), 1.0);
  pcl::PointCloud<pcl::PointXYZ> nan_only;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  nan_only.push_back(pcl::PointXYZ(nan, nan, nan));
  EXPECT_DOUBLE_EQ(unseenFraction(straightTruth(), nan_only), 1.0);
  EXPECT_DOUBLE_EQ(unseenFraction(CurveSkeleton(), scannedUpTo(1.0)), 0.0); // no length
  ObservabilityOptions bad;
  bad.radius_factor = 0.0;
  EXPECT_TRUE(std::isnan(unseenFraction(straightTruth(), scannedUpTo(1.0), bad)));
  bad = ObservabilityOptions();
  bad.min_points = 0;
  EXPECT_TRUE(std::isnan(unseenFraction(straightTruth(), scannedUpTo(1.0), bad)));
  bad = ObservabilityOptions();
  bad.sample_spacing_ratio = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(unseenFraction(straightTruth(), scannedUpTo(1.0), bad)));
}

} // namespace
