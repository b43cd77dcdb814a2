/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Statistics of a cross-section about a fitted circle, used by the re-centering
 * (Section 4.4): the median, the residual RMS, the robust trimming and the standard
 * deviation of the fitted centre, against values known in closed form and, for the centre,
 * against the scatter of repeated fits.
 */
#include <pcl_l1skeleton/recentering/circle_statistics.h>
#include <pcl_l1skeleton/recentering/ellipse_fit.h>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace
{
using pcl::l1skeleton::circleCenterStd;
using pcl::l1skeleton::circleRms;
using pcl::l1skeleton::trimToCircle;
using Points2 = std::vector<Eigen::Vector2d>;

constexpr double kPi = 3.14159265358979323846;

/** The point at angle t whose distance to the centre is radius + offset. */
Eigen::Vector2d
offsetPoint(const Eigen::Vector2d& center, double radius, double t, double offset)
{
  return center + (radius + offset) * Eigen::Vector2d(std::cos(t), std::sin(t));
}

TEST(Median, MiddleValueOrMeanOfTheTwoMiddleOnes)
{
  EXPECT_EQ(pcl::l1skeleton::median({}), 0.0);
  EXPECT_EQ(pcl::l1skeleton::median({4.0}), 4.0);
  EXPECT_EQ(pcl::l1skeleton::median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(pcl::l1skeleton::median({7.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(pcl::l1skeleton::median({2.0, 2.0, 9.0, 2.0, -1.0}), 2.0);
}

TEST(CircleRms, IsTheRootMeanSquareOfTheRadialOffsets)
{
  const Eigen::Vector2d c(1.0, -2.0);
  const double r = 0.5;
  const std::vector<double> offsets = {0.01, -0.03, 0.02, 0.0, -0.05};
  Points2 points;
  double sum = 0.0;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    points.push_back(offsetPoint(c, r, 1.3 * static_cast<double>(i), offsets[i]));
    sum += offsets[i] * offsets[i];
  }
  EXPECT_NEAR(circleRms(points, c, r), std::sqrt(sum / 5.0), 1e-14);
  EXPECT_EQ(circleRms({}, c, r), 0.0);
}

TEST(TrimToCircle, KeepsTheResidualsWithinFactorRobustDeviationsInOrder)
{
  const Eigen::Vector2d c(-3.0, 4.0);
  const double r = 2.0;
  // |offsets| are 0.01 .. 0.08 and one outlier: their median is 0.05, so the limit is
  // 1.4826 * 0.05 = 0.0741 for factor 1 and 0.2224 for factor 3.
  const std::vector<double> offsets = {0.01, -0.08, 0.03, -0.04, 0.5, -0.06, 0.07, -0.02, 0.05};
  Points2 points;
  for (std::size_t i = 0; i < offsets.size(); ++i)
    points.push_back(offsetPoint(c, r, 0.7 * static_cast<double>(i), offsets[i]));

  const auto keptFor = [&](double factor) {
    Points2 expected;
    const double limit = factor * 1.4826 * 0.05;
    for (std::size_t i = 0; i < offsets.size(); ++i)
      if (std::abs(offsets[i]) <= limit)
        expected.push_back(points[i]);
    return expected;
  };
  const Points2 one = trimToCircle(points, c, r, 1.0);
  ASSERT_EQ(one.size(), 7u); // 0.08 and the outlier go
  EXPECT_EQ(one, keptFor(1.0));
  const Points2 three = trimToCircle(points, c, r, 3.0);
  ASSERT_EQ(three.size(), 8u); // only the outlier goes
  EXPECT_EQ(three, keptFor(3.0));
  EXPECT_TRUE(trimToCircle({}, c, r, 3.0).empty());
}

TEST(CircleCenterStd, MatchesTheClosedFormForAFullEvenCircle)
{
  // n points evenly round the circle, offsets alternating +e and -e: at the true circle the
  // Jacobian rows are (-cos t, -sin t, -1), so J^T J = diag(n/2, n/2, n), the residual
  // variance is n e^2 / (n - 3), and the centre's standard deviation is e sqrt(2 / (n - 3))
  // in every direction.
  const Eigen::Vector2d c(0.3, 0.7);
  const double r = 1.5, e = 0.01;
  for (const int n : {8, 12, 40}) {
    Points2 points;
    for (int i = 0; i < n; ++i)
      points.push_back(offsetPoint(c, r, 2.0 * kPi * i / n, i % 2 == 0 ? e : -e));
    EXPECT_NEAR(circleCenterStd(points, c, r), e * std::sqrt(2.0 / (n - 3.0)), 1e-12) << n;
  }
}

TEST(CircleCenterStd, PredictsTheScatterOfFitsToANoisyHalfArc)
{
  // A half-arc pins the centre worse along its axis of symmetry than across it, and noise
  // moves the fitted centre by about what the formula says.
  const Eigen::Vector2d c(0.0, 0.0);
  const double r = 1.0, sigma = 0.03;
  const int n = 40, trials = 400;
  std::mt19937_64 engine(7);
  std::normal_distribution<double> noise(0.0, sigma);
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  double predicted = 0.0;
  int fitted = 0;
  for (int trial = 0; trial < trials; ++trial) {
    Points2 points;
    for (int i = 0; i < n; ++i)
      points.push_back(offsetPoint(c, r, kPi * (i + 0.5) / n, noise(engine)));
    Eigen::Vector2d center;
    double radius = 0.0;
    if (!pcl::l1skeleton::fitCircleGeometric(points, c, r, center, radius))
      continue;
    ++fitted;
    scatter += (center - c) * (center - c).transpose();
    predicted += circleCenterStd(points, center, radius);
  }
  ASSERT_GT(fitted, trials * 9 / 10);
  scatter /= fitted;
  predicted /= fitted;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  const double observed = std::sqrt(eigen.eigenvalues()(1));
  EXPECT_NEAR(predicted / observed, 1.0, 0.15) << predicted << " vs " << observed;
  // The worst direction is the arc's axis of symmetry (the y axis here): the same arc
  // round a full circle pins the centre several times better.
  EXPECT_GT(std::abs(eigen.eigenvectors()(1, 1)), 0.95);
  EXPECT_GT(predicted, 2.0 * sigma * std::sqrt(2.0 / (n - 3.0)));
}

TEST(CircleCenterStd, IsInfiniteWhenTheCentreIsNotDetermined)
{
  const Eigen::Vector2d c(0.0, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  // Three points fit any circle through them exactly: no degrees of freedom left.
  const Points2 three = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}};
  EXPECT_EQ(circleCenterStd(three, c, 1.0), inf);
  // Points all in one direction from the centre give rank-one normal equations.
  const Points2 ray = {{1.0, 0.0}, {1.1, 0.0}, {0.9, 0.0}, {1.2, 0.0}, {0.8, 0.0}};
  EXPECT_EQ(circleCenterStd(ray, c, 1.0), inf);
  EXPECT_EQ(circleCenterStd({}, c, 1.0), inf);
}

} // namespace
