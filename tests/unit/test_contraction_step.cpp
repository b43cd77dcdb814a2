/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * The fixed-point step of Eq. (4) against a direct evaluation of the equation from the
 * positions: attraction with L1 and Gaussian weights, with and without density weights,
 * the repulsion, their combination; the guard when a sample sits on an input point or on
 * another sample, and the cases without neighbours.
 */
#include <pcl_l1skeleton/contraction/contraction_step.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using pcl::l1skeleton::AttractionWeight;
using pcl::l1skeleton::attractionTerm;
using pcl::l1skeleton::contractionStep;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::repulsionTerm;
using unit::Random;

double
thetaOf(double r, double h)
{
  return std::exp(-(r * r) / ((h / 2.0) * (h / 2.0)));
}

// Eq. (4), first term: sum_j q_j alpha_ij / d_j / sum_j alpha_ij / d_j over the points
// within h, alpha = theta(r) / r (L1 median) or theta(r) (Gaussian mean).
Eigen::Vector3d
directAttraction(const Eigen::Vector3d& x, const Points& q, const std::vector<double>& inv_d,
                 double h, AttractionWeight kind, double& total)
{
  Eigen::Vector3d num = Eigen::Vector3d::Zero();
  total = 0.0;
  for (std::size_t j = 0; j < q.size(); ++j) {
    const double r = (x - q[j]).norm();
    if (r > h)
      continue;
    double alpha = thetaOf(r, h);
    if (kind == AttractionWeight::L1Median)
      alpha /= r;
    if (!inv_d.empty())
      alpha *= inv_d[j];
    num += alpha * q[j];
    total += alpha;
  }
  return num / total;
}

// Eq. (4), second term without mu sigma: sum (x - x_i') beta / sum beta, beta = theta / r^2.
Eigen::Vector3d
directRepulsion(const Eigen::Vector3d& x, const Points& s, const std::vector<int>& nb, double h)
{
  Eigen::Vector3d num = Eigen::Vector3d::Zero();
  double den = 0.0;
  for (const int i : nb) {
    const Eigen::Vector3d d = x - s[static_cast<std::size_t>(i)];
    const double beta = thetaOf(d.norm(), h) / d.squaredNorm();
    num += beta * d;
    den += beta;
  }
  return num / den;
}

void
inputNeighbours(const Eigen::Vector3d& x, const Points& q, double h, std::vector<int>& idx,
                std::vector<double>& d2)
{
  const unit::BruteForceSearch search(q);
  search.radiusSearch(x, h, idx, d2);
}

struct Scene
{
  Points q, s;
  std::vector<double> inv_d;
  std::vector<int> s_nb;
  Eigen::Vector3d x;
  double h;
};

Scene
randomScene(std::uint64_t seed, std::size_t nq, std::size_t ns)
{
  Random rng(seed);
  Scene sc;
  sc.h = rng.uniform(0.3, 1.0);
  sc.x = rng.inBox(-0.2, 0.2);
  for (std::size_t j = 0; j < nq; ++j) {
    sc.q.push_back(rng.inBox(-1.0, 1.0));
    sc.inv_d.push_back(1.0 / rng.uniform(1.0, 30.0));
  }
  sc.s.push_back(sc.x); // the sample itself
  for (std::size_t i = 0; i < ns; ++i) {
    sc.s.push_back(sc.x + sc.h * rng.inBox(-0.5, 0.5));
    sc.s_nb.push_back(static_cast<int>(i + 1));
  }
  return sc;
}

TEST(ContractionStep, AttractionMatchesEquationFour)
{
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u})
    for (const std::size_t nq : {1u, 20u, 500u})
      for (const auto kind : {AttractionWeight::L1Median, AttractionWeight::GaussianMean})
        for (const bool weighted : {false, true}) {
          Scene sc = randomScene(seed, nq, 5);
          // Make sure at least one point is in the neighbourhood.
          sc.q.push_back(sc.x + Eigen::Vector3d(0.1, 0.0, 0.0) * sc.h);
          sc.inv_d.push_back(0.5);
          std::vector<int> idx;
          std::vector<double> d2;
          inputNeighbours(sc.x, sc.q, sc.h, idx, d2);
          const std::vector<double> w = weighted ? sc.inv_d : std::vector<double>{};
          double total = -1.0, expected_total = 0.0;
          const Eigen::Vector3d got = attractionTerm(sc.x, sc.q, w, idx, d2, sc.h, kind, &total);
          const Eigen::Vector3d expected = directAttraction(sc.x, sc.q, w, sc.h, kind, expected_total);
          EXPECT_LT((got - expected).norm(), 1e-12) << "seed " << seed << " nq " << nq;
          EXPECT_NEAR(total, expected_total, 1e-10 * expected_total);
          // No weights and weights all 1 are the same thing.
          if (!weighted) {
            const std::vector<double> ones(sc.q.size(), 1.0);
            EXPECT_LT((attractionTerm(sc.x, sc.q, ones, idx, d2, sc.h, kind) - got).norm(), 1e-15);
          }
        }
}

TEST(ContractionStep, RepulsionAndStepMatchEquationFour)
{
  for (const std::uint64_t seed : {5u, 6u, 7u})
    for (const std::size_t ns : {1u, 4u, 40u})
      for (const auto kind : {AttractionWeight::L1Median, AttractionWeight::GaussianMean}) {
        Scene sc = randomScene(seed, 300, ns);
        std::vector<int> idx;
        std::vector<double> d2;
        inputNeighbours(sc.x, sc.q, sc.h, idx, d2);
        ASSERT_FALSE(idx.empty());
        const Eigen::Vector3d rep = repulsionTerm(sc.x, sc.s, sc.s_nb, sc.h);
        EXPECT_LT((rep - directRepulsion(sc.x, sc.s, sc.s_nb, sc.h)).norm(), 1e-12);
        for (const double mu : {0.0, 0.35, 0.49})
          for (const double sigma : {1.0 / 3.0, 0.7, 1.0}) {
            double total = 0.0;
            const Eigen::Vector3d expected =
                directAttraction(sc.x, sc.q, sc.inv_d, sc.h, kind, total) +
                mu * sigma * directRepulsion(sc.x, sc.s, sc.s_nb, sc.h);
            const Eigen::Vector3d got = contractionStep(sc.x, sc.q, sc.inv_d, idx, d2, sc.s,
                                                        sc.s_nb, sigma, mu, sc.h, kind);
            EXPECT_LT((got - expected).norm(), 1e-12);
          }
      }
}

TEST(ContractionStep, SymmetricNeighbourhoodsAreFixedPoints)
{
  // Input points and samples symmetric about x: attraction gives x, repulsion cancels.
  const Eigen::Vector3d x(0.3, -0.1, 2.0);
  Points q, s{x};
  std::vector<int> nb;
  for (int k = 0; k < 3; ++k)
    for (const double sign : {-1.0, 1.0}) {
      q.push_back(x + sign * 0.2 * Eigen::Vector3d::Unit(k));
      q.push_back(x + sign * 0.35 * Eigen::Vector3d::Unit(k));
      s.push_back(x + sign * 0.1 * Eigen::Vector3d::Unit(k));
      nb.push_back(static_cast<int>(s.size()) - 1);
    }
  std::vector<int> idx;
  std::vector<double> d2;
  inputNeighbours(x, q, 0.5, idx, d2);
  for (const auto kind : {AttractionWeight::L1Median, AttractionWeight::GaussianMean}) {
    const Eigen::Vector3d next = contractionStep(x, q, {}, idx, d2, s, nb, 1.0, 0.45, 0.5, kind);
    EXPECT_LT((next - x).norm(), 1e-14);
  }
  EXPECT_LT(repulsionTerm(x, s, nb, 0.5).norm(), 1e-14);
}

TEST(ContractionStep, SampleOnAnInputPointStaysFinite)
{
  // The sample sits exactly on an input point (r = 0): 1/r would be infinite; the guard
  // gives that point a large finite weight instead, so the L1 median goes (almost) to it.
  Random rng(11);
  Points q;
  for (int j = 0; j < 50; ++j)
    q.push_back(rng.inBox(-0.5, 0.5));
  const Eigen::Vector3d x = q[7];
  std::vector<int> idx;
  std::vector<double> d2;
  inputNeighbours(x, q, 1.0, idx, d2);
  double total = 0.0;
  const Eigen::Vector3d l1 =
      attractionTerm(x, q, {}, idx, d2, 1.0, AttractionWeight::L1Median, &total);
  EXPECT_TRUE(l1.allFinite());
  EXPECT_TRUE(std::isfinite(total));
  double gaussian_total = 0.0;
  const Eigen::Vector3d mean =
      directAttraction(x, q, {}, 1.0, AttractionWeight::GaussianMean, gaussian_total);
  EXPECT_LT((l1 - x).norm(), 0.1 * (mean - x).norm());
  // A sample on another sample: the repulsion stays finite too.
  const Points s = {x, x, x + Eigen::Vector3d(0.1, 0, 0)};
  const Eigen::Vector3d rep = repulsionTerm(x, s, {1, 2}, 1.0);
  EXPECT_TRUE(rep.allFinite());
  const Eigen::Vector3d step =
      contractionStep(x, q, {}, idx, d2, s, {1, 2}, 1.0, 0.35, 1.0, AttractionWeight::L1Median);
  EXPECT_TRUE(step.allFinite());
  // Only coincident samples: no offset to repel along.
  EXPECT_LT(repulsionTerm(x, s, {1}, 1.0).norm(), 1e-15);
}

TEST(ContractionStep, NoNeighbourMeansNoMove)
{
  const Points q = {{10, 0, 0}};
  const Points s = {{0, 0, 0}, {0.1, 0, 0}};
  const Eigen::Vector3d x(0, 0, 0);
  double total = -1.0;
  EXPECT_EQ(attractionTerm(x, q, {}, {}, {}, 1.0, AttractionWeight::L1Median, &total), x);
  EXPECT_EQ(total, 0.0);
  EXPECT_EQ(repulsionTerm(x, s, {}, 1.0), Eigen::Vector3d::Zero());
  // No input point within h: the sample waits, whatever its sample neighbours push.
  for (const auto kind : {AttractionWeight::L1Median, AttractionWeight::GaussianMean})
    EXPECT_EQ(contractionStep(x, q, {}, {}, {}, s, {1}, 1.0, 0.4, 1.0, kind), x);
  // Input neighbours whose density weights are all zero pull nothing either.
  const std::vector<double> zero = {0.0};
  EXPECT_EQ(contractionStep(x, q, zero, {0}, {100.0}, s, {1}, 1.0, 0.4, 20.0,
                            AttractionWeight::L1Median),
            x);
}

} // namespace
