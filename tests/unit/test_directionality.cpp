/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Directionality (Eq. 2) against a direct evaluation: the weighted covariance written out
 * and decomposed by Eigen's general (non-symmetric) eigen solver; the exact cases of
 * collinear neighbours (sigma = 1), an isotropic neighbourhood (sigma = 1/3), no
 * neighbour and coincident neighbours, and invariance under rigid motions.
 */
#include <pcl_l1skeleton/contraction/directionality.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

namespace
{
using pcl::l1skeleton::computeDirectionality;
using pcl::l1skeleton::Directionality;
using pcl::l1skeleton::Points;
using unit::Random;

struct Reference
{
  double sigma;
  Eigen::Vector3d direction;
  double gap; // relative gap between the two largest eigenvalues
};

// C = sum theta(|x - x_i|) (x - x_i)(x - x_i)^T with theta(r) = exp(-r^2 / (h/2)^2), then
// sigma = lambda_max / sum(lambda) and the eigenvector of lambda_max.
Reference
directReference(const Eigen::Vector3d& x, const Points& s, const std::vector<int>& nb, double h)
{
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const int i : nb) {
    const Eigen::Vector3d d = x - s[static_cast<std::size_t>(i)];
    c += std::exp(-d.squaredNorm() / (0.25 * h * h)) * d * d.transpose();
  }
  const Eigen::EigenSolver<Eigen::Matrix3d> solver(c);
  Eigen::Vector3d lambda = solver.eigenvalues().real();
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lambda[a] > lambda[b]; });
  const double sum = lambda.sum();
  Reference r;
  r.sigma = lambda[order[0]] / sum;
  r.direction = solver.eigenvectors().col(order[0]).real().normalized();
  r.gap = (lambda[order[0]] - lambda[order[1]]) / sum;
  return r;
}

TEST(Directionality, MatchesDirectEigenDecomposition)
{
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u})
    for (const int n : {2, 3, 10, 60}) {
      Random rng(seed);
      const double h = rng.uniform(0.5, 2.0);
      // An anisotropic neighbourhood: stretched along a random axis by a random amount.
      const Eigen::Vector3d axis = rng.onSphere();
      const double stretch = rng.uniform(1.0, 5.0);
      const Eigen::Vector3d x = rng.inBox(-1.0, 1.0);
      Points s{x}; // the sample itself, index 0, not among its neighbours
      std::vector<int> nb;
      for (int i = 0; i < n; ++i) {
        Eigen::Vector3d d = rng.inBox(-0.3, 0.3) * h;
        d += (stretch - 1.0) * axis.dot(d) * axis;
        s.push_back(x + d);
        nb.push_back(i + 1);
      }
      const Directionality got = computeDirectionality(x, s, nb, h);
      const Reference ref = directReference(x, s, nb, h);
      EXPECT_EQ(got.neighbors, n);
      EXPECT_NEAR(got.sigma, ref.sigma, 1e-10) << "seed " << seed << " n " << n;
      EXPECT_GE(got.sigma, 1.0 / 3.0 - 1e-12);
      EXPECT_LE(got.sigma, 1.0 + 1e-12);
      EXPECT_NEAR(got.direction.norm(), 1.0, 1e-12);
      // The direction is defined up to sign, and only when the largest eigenvalue is simple.
      if (ref.gap > 1e-3) {
        EXPECT_NEAR(std::abs(got.direction.dot(ref.direction)), 1.0, 1e-8);
      }
    }
}

TEST(Directionality, CollinearNeighboursGiveSigmaOneAlongTheLine)
{
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    Random rng(seed);
    const Eigen::Vector3d dir = rng.onSphere();
    const Eigen::Vector3d x = rng.inBox(-5.0, 5.0);
    Points s;
    std::vector<int> nb;
    for (int i = 0; i < 7; ++i) {
      s.push_back(x + rng.uniform(-1.0, 1.0) * dir);
      nb.push_back(i);
    }
    const Directionality d = computeDirectionality(x, s, nb, 1.5);
    EXPECT_NEAR(d.sigma, 1.0, 1e-12);
    EXPECT_NEAR(std::abs(d.direction.dot(dir)), 1.0, 1e-12);
    EXPECT_EQ(d.neighbors, 7);
  }
  // A single neighbour is a line too.
  const Points one = {{0, 2, 0}};
  const Directionality d = computeDirectionality({0, 0, 0}, one, {0}, 3.0);
  EXPECT_NEAR(d.sigma, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(d.direction.y()), 1.0, 1e-12);
}

TEST(Directionality, IsotropicNeighbourhoodGivesOneThird)
{
  // Exactly isotropic: the six points +-r e_k give C = 2 theta r^2 I.
  const Eigen::Vector3d x(1, 2, 3);
  Points s;
  for (int k = 0; k < 3; ++k) {
    s.push_back(x + 0.4 * Eigen::Vector3d::Unit(k));
    s.push_back(x - 0.4 * Eigen::Vector3d::Unit(k));
  }
  std::vector<int> nb(6);
  std::iota(nb.begin(), nb.end(), 0);
  EXPECT_NEAR(computeDirectionality(x, s, nb, 1.0).sigma, 1.0 / 3.0, 1e-12);
  // Statistically isotropic: a uniform ball of many points.
  Random rng(17);
  Points ball;
  std::vector<int> all;
  while (ball.size() < 4000) {
    const Eigen::Vector3d p = rng.inBox(-1.0, 1.0);
    if (p.norm() <= 1.0) {
      all.push_back(static_cast<int>(ball.size()));
      ball.push_back(x + p);
    }
  }
  const double sigma = computeDirectionality(x, ball, all, 2.0).sigma;
  EXPECT_NEAR(sigma, 1.0 / 3.0, 0.03);
  // A flat disc lies half-way: two equal axes, sigma near 1/2.
  Points disc;
  for (const auto& p : ball)
    disc.emplace_back(p.x(), p.y(), x.z());
  EXPECT_NEAR(computeDirectionality(x, disc, all, 2.0).sigma, 0.5, 0.03);
}

TEST(Directionality, NoNeighbourOrCoincidentNeighbours)
{
  const Points s = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
  const Directionality none = computeDirectionality({1, 1, 1}, s, {}, 1.0);
  EXPECT_EQ(none.neighbors, 0);
  EXPECT_DOUBLE_EQ(none.sigma, 1.0 / 3.0);
  EXPECT_EQ(none.direction, Eigen::Vector3d::UnitX());
  // All neighbours on the sample itself: the covariance is zero, no direction exists.
  const Directionality same = computeDirectionality({1, 1, 1}, s, {1, 2}, 1.0);
  EXPECT_EQ(same.neighbors, 2);
  EXPECT_DOUBLE_EQ(same.sigma, 1.0 / 3.0);
  EXPECT_EQ(same.direction, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(std::isfinite(same.sigma));
}

TEST(Directionality, InvariantUnderRigidMotion)
{
  Random rng(23);
  Points s;
  std::vector<int> nb;
  const Eigen::Vector3d x(0.1, -0.2, 0.3);
  for (int i = 0; i < 30; ++i) {
    s.push_back(x + Eigen::Vector3d(rng.uniform(-1.0, 1.0), 0.2 * rng.uniform(-1.0, 1.0),
                                    0.1 * rng.uniform(-1.0, 1.0)));
    nb.push_back(i);
  }
  const Directionality d = computeDirectionality(x, s, nb, 1.2);
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(100, -50, 7);
  Points moved;
  for (const auto& p : s)
    moved.push_back(rot * p + shift);
  const Directionality dm = computeDirectionality(rot * x + shift, moved, nb, 1.2);
  EXPECT_NEAR(dm.sigma, d.sigma, 1e-9);
  EXPECT_NEAR(std::abs(dm.direction.dot(rot * d.direction)), 1.0, 1e-9);
  // The order of the neighbours does not matter.
  std::vector<int> reversed(nb.rbegin(), nb.rend());
  EXPECT_NEAR(computeDirectionality(x, s, reversed, 1.2).sigma, d.sigma, 1e-12);
}

} // namespace

// The closed-form sigma of the contraction against the eigendecomposition of
// directionalityFromCovariance: random covariances of every shape (isotropic, flat, a
// line, nearly isotropic, nearly a line), scales from 1e-6 to 1e6, and degenerate ones.
TEST(Directionality, ClosedFormSigmaMatchesTheEigendecomposition)
{
  Random rng(91);
  int cases = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double scale = std::pow(10.0, rng.uniform(-6.0, 6.0));
    Eigen::Vector3d lambda(rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.0));
    switch (trial % 6) {
    case 0: lambda = Eigen::Vector3d::Ones(); break;                              // isotropic
    case 1: lambda.z() = 0.0; break;                                              // flat
    case 2: lambda.y() = lambda.z() = 0.0; break;                                 // a line
    case 3: lambda = Eigen::Vector3d::Ones() + 1e-9 * lambda; break;              // nearly isotropic
    case 4: lambda.y() *= 1e-9; lambda.z() *= 1e-9; break;                        // nearly a line
    default: break;
    }
    const Eigen::Matrix3d rotation =
        Eigen::Quaterniond(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
            .normalized()
            .toRotationMatrix();
    const Eigen::Matrix3d c = rotation * (scale * scale * lambda).asDiagonal() * rotation.transpose();
    const double h = scale;
    const double want = pcl::l1skeleton::directionalityFromCovariance(c, 10, h).sigma;
    const double got = pcl::l1skeleton::sigmaFromCovariance(c, h);
    ASSERT_NEAR(got, want, 1e-9) << "trial " << trial << " lambda " << lambda.transpose();
    ASSERT_GE(got, 1.0 / 3.0);
    ASSERT_LE(got, 1.0);
    ++cases;
  }
  EXPECT_EQ(cases, 3000);
  // Degenerate: zero, and negligible against h, give 1/3 as the eigendecomposition does.
  EXPECT_EQ(pcl::l1skeleton::sigmaFromCovariance(Eigen::Matrix3d::Zero(), 1.0), 1.0 / 3.0);
  EXPECT_EQ(pcl::l1skeleton::sigmaFromCovariance(1e-30 * Eigen::Matrix3d::Identity(), 1.0), 1.0 / 3.0);
  EXPECT_EQ(pcl::l1skeleton::directionalityFromCovariance(Eigen::Matrix3d::Zero(), 0, 1.0).sigma,
            1.0 / 3.0);
}
