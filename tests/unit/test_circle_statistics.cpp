/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Statistics of a cross-section about a fitted circle, used by the re-centering
 * (Section 4.4): the median, the residual RMS, the robust trimming and the standard
 * deviation of the fitted centre, against values known in closed form and, for the centre,
 * against the scatter of repeated fits; the sector lack of fit in closed form, and on a noisy
 * tube's section against a section of two tubes.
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
using pcl::l1skeleton::circleSectorLackOfFit;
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

TEST(CircleSectorLackOfFit, ZeroForNoiseThatCancelsInEverySector)
{
  const Eigen::Vector2d c(0.3, -0.2);
  Points2 cancelling;
  for (int k = 0; k < 64; ++k) {
    // +0.1 and -0.1 alternate: each 45-degree sector holds 8 points, 4 of each.
    cancelling.push_back(offsetPoint(c, 1.5, 2.0 * kPi * (k + 0.5) / 64.0, k % 2 == 0 ? 0.1 : -0.1));
  }
  EXPECT_NEAR(circleSectorLackOfFit(cancelling, c, 1.5), 0.0, 1e-9);
  EXPECT_EQ(circleSectorLackOfFit({}, c, 1.5), 0.0);
  // Residuals all exactly 0: nothing to compare them with.
  EXPECT_EQ(circleSectorLackOfFit({{1.5, 0.0}, {0.0, 1.5}, {-1.5, 0.0}, {0.0, -1.5}}, {0.0, 0.0}, 1.5, 1), 0.0);
}

TEST(CircleSectorLackOfFit, AWrongRadiusGivesTheRootOfTheSectorCount)
{
  // Every residual is +0.05: the RMS is 0.05, every sector's mean is 0.05, and its standard
  // error 0.05 / sqrt(n), so the value is sqrt(n) for the fullest sector (n = 16).
  const Eigen::Vector2d c(-1.0, 2.0);
  Points2 points;
  for (int k = 0; k < 8 * 16; ++k)
    points.push_back(offsetPoint(c, 0.5, 2.0 * kPi * (k + 0.5) / 128.0, 0.05));
  EXPECT_NEAR(circleSectorLackOfFit(points, c, 0.5), 4.0, 1e-9);
  // A sector below min_per_sector does not count: 3 more points far out in a sector of
  // their own make the value theirs only when they are allowed to.
  Points2 lopsided;
  for (int k = 0; k < 40; ++k)
    lopsided.push_back(offsetPoint(c, 0.5, 0.1 + 0.01 * k, 0.01 * (k % 2 == 0 ? 1.0 : -1.0)));
  for (int k = 0; k < 3; ++k)
    lopsided.push_back(offsetPoint(c, 0.5, kPi / 2.0 + 0.1 * k, 0.3));
  const double with_three = circleSectorLackOfFit(lopsided, c, 0.5, 3);
  const double without = circleSectorLackOfFit(lopsided, c, 0.5, 4);
  EXPECT_GT(with_three, 1.5);
  EXPECT_LT(without, 0.5);
}

TEST(CircleSectorLackOfFit, TellsANoisyTubeFromACircleRoundTwoTubes)
{
  // Noise of a quarter of the radius on one tube's full section, against the sections of
  // two touching tubes of the same radius with the same noise, each fitted by the
  // geometric circle fit. The RMS alone does not tell them apart at the noisy threshold
  // (0.3 r); the sectors do.
  std::mt19937_64 rng(41);
  std::normal_distribution<double> noise(0.0, 0.25);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi);
  Points2 one, two;
  for (int k = 0; k < 240; ++k) {
    one.push_back(offsetPoint({0.0, 0.0}, 1.0, angle(rng), noise(rng)));
    const Eigen::Vector2d centre(k % 2 == 0 ? -1.0 : 1.0, 0.0);
    two.push_back(offsetPoint(centre, 1.0, angle(rng), noise(rng)));
  }
  const auto fit = [](const Points2& p, Eigen::Vector2d& c, double& r) {
    Eigen::Vector2d c0;
    double r0 = 0.0;
    return pcl::l1skeleton::fitCircleAlgebraic(p, c0, r0) &&
           pcl::l1skeleton::fitCircleGeometric(p, c0, r0, c, r, 100);
  };
  Eigen::Vector2d c1, c2;
  double r1 = 0.0, r2 = 0.0;
  ASSERT_TRUE(fit(one, c1, r1));
  ASSERT_TRUE(fit(two, c2, r2));
  EXPECT_LT(circleRms(one, c1, r1), 0.3 * r1);
  EXPECT_LT(circleSectorLackOfFit(one, c1, r1), 3.5);
  EXPECT_GT(circleSectorLackOfFit(two, c2, r2), 3.5);
}

} // namespace
