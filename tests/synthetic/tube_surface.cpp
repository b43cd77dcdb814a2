/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/centerline_distance.h>
#include <pcl_l1skeleton/synthetic/random.h>
#include <pcl_l1skeleton/synthetic/sample_centerline.h>
#include <pcl_l1skeleton/synthetic/shapes.h>
#include <pcl_l1skeleton/synthetic/tube_surface.h>
#include <pcl_l1skeleton/synthetic/tube_union.h>

#include "synthetic/brute_force.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace pcl::l1skeleton::synthetic;

namespace
{
Centerline
segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra, double rb)
{
  Centerline c;
  c.nodes = {a, b};
  c.radius = {ra, rb};
  c.edges = {{0, 1}};
  return c;
}

/** \brief Whether count is within 5 standard deviations of a binomial(n, p) count. */
void
expectBinomial(std::size_t count, std::size_t n, double p, const std::string& what)
{
  const double mean = p * n, sd = std::sqrt(n * p * (1.0 - p));
  EXPECT_NEAR(static_cast<double>(count), mean, 5.0 * sd) << what;
}
} // namespace

TEST(SyntheticTubeSurface, PointsLieOnTheBoundaryOfTheUnion)
{
  for (const Shape shape : allShapes()) {
    const Centerline c = makeShape(shape, 2);
    std::vector<Eigen::Vector3d> normals;
    const pcl::l1skeleton::Points points = sampleTubeSurface(c, 5000, 7, &normals);
    ASSERT_EQ(points.size(), 5000u);
    ASSERT_EQ(normals.size(), 5000u);
    double worst = 0.0;
    std::vector<double> cosines;
    for (std::size_t i = 0; i < points.size(); ++i) {
      // On the surface of one tube and strictly inside none (brute force over all edges).
      const double clearance = tubeClearance(c, points[i]);
      worst = std::max(worst, std::abs(clearance));
      // The normal is the unit gradient of the clearance of the tube the point lies on
      // (central differences), so it points out of the union.
      ASSERT_NEAR(normals[i].norm(), 1.0, 1e-12);
      std::size_t own = 0;
      while (own < c.edges.size() && std::abs(brute::edgeClearance(c, own, points[i])) > 1e-8)
        ++own;
      ASSERT_LT(own, c.edges.size()) << shapeName(shape);
      Eigen::Vector3d gradient;
      const double h = 1e-7;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d dk = h * Eigen::Vector3d::Unit(k);
        gradient[k] = (brute::edgeClearance(c, own, points[i] + dk) -
                       brute::edgeClearance(c, own, points[i] - dk)) / (2.0 * h);
      }
      cosines.push_back(gradient.normalized().dot(normals[i]));
    }
    // All but the rare points within h of the rim between a cone and its half ball, where
    // the gradient jumps.
    std::sort(cosines.begin(), cosines.end());
    EXPECT_GT(cosines[cosines.size() / 1000], 1.0 - 1e-6) << shapeName(shape);
    EXPECT_GT(cosines.front(), 0.0) << shapeName(shape);
    EXPECT_LT(worst, 1e-6) << shapeName(shape);
  }
}

TEST(SyntheticTubeSurface, DistanceToCenterlineIsTheRadiusOnConstantTubes)
{
  // With one radius everywhere the clearance is the distance to the centerline minus it.
  for (const Shape shape : {Shape::Torus, Shape::Helix, Shape::Y, Shape::Star, Shape::Ladder, Shape::CubeWireframe}) {
    const Centerline c = makeShape(shape);
    const pcl::l1skeleton::Points points = sampleTubeSurface(c, 3000, 1);
    for (const Eigen::Vector3d& p : points) {
      double r;
      const double d = distanceToCenterline(c, p, &r);
      ASSERT_NEAR(d, r, 1e-6) << shapeName(shape);
    }
  }
}

TEST(SyntheticTubeSurface, UniformByAreaOnACylinder)
{
  // Cylinder of length 2 and radius 0.1 along x, closed by two half balls.
  const double length = 2.0, r = 0.1;
  const Centerline c = segment({0, 0, 0}, {length, 0, 0}, r, r);
  const std::size_t n = 100000;
  const pcl::l1skeleton::Points points = sampleTubeSurface(c, n, 3);
  const double side = 2.0 * M_PI * r * length, caps = 4.0 * M_PI * r * r;
  std::size_t on_side = 0;
  std::vector<std::size_t> axial(10, 0), angular(8, 0);
  for (const Eigen::Vector3d& p : points) {
    if (p.x() <= 0.0 || p.x() >= length)
      continue;
    ++on_side;
    ++axial[std::min<std::size_t>(9, static_cast<std::size_t>(p.x() / length * 10.0))];
    const double a = std::atan2(p.z(), p.y()) + M_PI;
    ++angular[std::min<std::size_t>(7, static_cast<std::size_t>(a / (2.0 * M_PI) * 8.0))];
  }
  expectBinomial(on_side, n, side / (side + caps), "side vs caps");
  for (std::size_t k = 0; k < axial.size(); ++k)
    expectBinomial(axial[k], on_side, 0.1, "axial bin " + std::to_string(k));
  for (std::size_t k = 0; k < angular.size(); ++k)
    expectBinomial(angular[k], on_side, 0.125, "angular bin " + std::to_string(k));
}

TEST(SyntheticTubeSurface, UniformByAreaOnACone)
{
  // Radius 0.05 + 0.1 s for s in [0, 1]: the side's area up to s is pi * slant factor *
  // (0.1 s + 0.1 s^2), so equal-area bins end where 0.1 s + 0.1 s^2 = k / 10 * 0.2.
  const Centerline c = segment({0, 0, 0}, {1, 0, 0}, 0.05, 0.15);
  const std::size_t n = 100000;
  const pcl::l1skeleton::Points points = sampleTubeSurface(c, n, 4);
  const double slant = std::sqrt(1.0 + 0.01);
  const double side = M_PI * (0.05 + 0.15) * slant, caps = 2.0 * M_PI * (0.05 * 0.05 + 0.15 * 0.15);
  std::vector<double> edges;
  for (int k = 0; k <= 10; ++k) {
    const double area = 0.2 * k / 10.0; // of 0.1 s + 0.1 s^2
    edges.push_back((-0.1 + std::sqrt(0.01 + 0.4 * area)) / 0.2);
  }
  std::size_t on_side = 0;
  std::vector<std::size_t> bins(10, 0);
  for (const Eigen::Vector3d& p : points) {
    if (p.x() <= 0.0 || p.x() >= 1.0)
      continue;
    ++on_side;
    const std::size_t k = std::upper_bound(edges.begin(), edges.end(), p.x()) - edges.begin() - 1;
    ++bins[std::min<std::size_t>(9, k)];
  }
  expectBinomial(on_side, n, side / (side + caps), "side vs caps");
  for (std::size_t k = 0; k < bins.size(); ++k)
    expectBinomial(bins[k], on_side, 0.1, "equal-area bin " + std::to_string(k));
}

TEST(SyntheticTubeSurface, NoInteriorWallsNorDoubledJointOnAnL)
{
  // Two capsules of radius r and length L at right angles from the origin, along x and y.
  // Their union's boundary, worked out by hand:
  //  - each cylinder side loses the part inside the other cylinder, where 0 < x < y (or
  //    0 < y < x): an area 2 r^2 each;
  //  - of the sphere at the joint only the quarter x < 0, y < 0 is left: pi r^2;
  //  - the two far half balls: 2 pi r^2 each.
  const double r = 0.1, L = 1.0;
  Centerline c;
  c.nodes = {{0, 0, 0}, {L, 0, 0}, {0, L, 0}};
  c.radius.assign(3, r);
  c.edges = {{0, 1}, {0, 2}};
  const double total = 2.0 * (2.0 * M_PI * r * L - 2.0 * r * r) + M_PI * r * r + 4.0 * M_PI * r * r;
  const std::size_t n = 200000;
  const pcl::l1skeleton::Points points = sampleTubeSurface(c, n, 5);
  std::size_t joint = 0, far_caps = 0, inside_wall = 0;
  for (const Eigen::Vector3d& p : points) {
    joint += p.x() < 0.0 && p.y() < 0.0;
    far_caps += p.x() > L || p.y() > L;
    inside_wall += p.x() > 0.0 && p.y() > 0.0 && p.x() < L && p.y() < L &&
                   std::hypot(p.x(), p.z()) < r - 1e-9 && std::hypot(p.y(), p.z()) < r - 1e-9;
  }
  expectBinomial(joint, n, M_PI * r * r / total, "quarter sphere at the joint");
  expectBinomial(far_caps, n, 4.0 * M_PI * r * r / total, "far half balls");
  EXPECT_EQ(inside_wall, 0u);
}

TEST(SyntheticTubeSurface, DeterministicAndSeedDependent)
{
  const Centerline c = makeShape(Shape::Tree, 0);
  std::vector<Eigen::Vector3d> na, nb;
  const pcl::l1skeleton::Points a = sampleTubeSurface(c, 2000, 9, &na);
  const pcl::l1skeleton::Points b = sampleTubeSurface(c, 2000, 9, &nb);
  const pcl::l1skeleton::Points other = sampleTubeSurface(c, 2000, 10);
  EXPECT_EQ(a, b);
  EXPECT_EQ(na, nb);
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    same += a[i] == other[i];
  EXPECT_EQ(same, 0u);
  // A prefix property: asking for fewer points gives the first ones.
  const pcl::l1skeleton::Points few = sampleTubeSurface(c, 10, 9);
  EXPECT_TRUE(std::equal(few.begin(), few.end(), a.begin()));
}

TEST(SyntheticTubeSurface, ExactCountAndInvalidInput)
{
  const Centerline c = makeY();
  for (const std::size_t n : {0u, 1u, 2u, 333u})
    EXPECT_EQ(sampleTubeSurface(c, n, 1).size(), n);
  Centerline bad = c;
  bad.radius[0] = -1.0;
  std::vector<Eigen::Vector3d> normals{Eigen::Vector3d::Zero()};
  EXPECT_TRUE(sampleTubeSurface(bad, 100, 1, &normals).empty());
  EXPECT_TRUE(normals.empty());
  EXPECT_TRUE(sampleTubeSurface(Centerline(), 100, 1).empty());
  const TubeSurfaceSampler sampler(bad);
  Random rng(1);
  Eigen::Vector3d p, q;
  EXPECT_FALSE(sampler.draw(rng, p, q));
  EXPECT_EQ(sampler.tubes().size(), 0u);
}

TEST(SyntheticTubeUnion, ContainsMatchesBruteForce)
{
  for (const Shape shape : allShapes()) {
    const Centerline c = makeShape(shape, 3);
    const TubeUnion tubes(c);
    ASSERT_EQ(tubes.size(), c.edges.size());
    Random rng(17);
    const Eigen::AlignedBox3d box = tubeBoundingBox(c);
    int inside = 0;
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3d p =
          box.min() - 0.1 * box.sizes() +
          Eigen::Vector3d(rng.uniform(), rng.uniform(), rng.uniform()).cwiseProduct(1.2 * box.sizes());
      const double clearance = tubeClearance(c, p);
      for (const double depth : {0.0, 0.01}) {
        if (std::abs(clearance + depth) < 1e-9) // on the level set: either answer is right
          continue;
        ASSERT_EQ(tubes.contains(p, depth), clearance < -depth) << shapeName(shape);
      }
      inside += clearance < 0.0;
    }
    EXPECT_GT(inside, 0) << shapeName(shape);
  }
}

TEST(SyntheticTubeUnion, SegmentHitsMatchesDenseSampling)
{
  // Brute force: the clearance is (1 + slope)-Lipschitz, so on a segment sampled every h a
  // true minimum below 0 cannot hide behind samples above (1 + slope) h / 2.
  for (const Shape shape : {Shape::Figure, Shape::Tree, Shape::Torus}) {
    const Centerline c = makeShape(shape, 4);
    const TubeUnion tubes(c);
    const Eigen::AlignedBox3d box = tubeBoundingBox(c);
    Random rng(23);
    int hits = 0, misses = 0;
    for (int i = 0; i < 300; ++i) {
      const auto randomPoint = [&] {
        return Eigen::Vector3d(box.min() + Eigen::Vector3d(rng.uniform(), rng.uniform(), rng.uniform()).cwiseProduct(box.sizes()));
      };
      const Eigen::Vector3d a = randomPoint();
      // Short segments too, so that near misses are common.
      const Eigen::Vector3d b = a + (randomPoint() - a) * (i % 2 ? 1.0 : 0.2);
      const int steps = 2000;
      const double h = (b - a).norm() / steps;
      double lowest = std::numeric_limits<double>::infinity();
      for (int k = 0; k <= steps; ++k)
        lowest = std::min(lowest, tubeClearance(c, a + (static_cast<double>(k) / steps) * (b - a)));
      if (lowest < 0.0) {
        EXPECT_TRUE(tubes.segmentHits(a, b)) << shapeName(shape) << " segment " << i;
        ++hits;
      }
      else if (lowest > 1.5 * h) {
        EXPECT_FALSE(tubes.segmentHits(a, b)) << shapeName(shape) << " segment " << i;
        ++misses;
      }
    }
    EXPECT_GT(hits, 30) << shapeName(shape);
    EXPECT_GT(misses, 30) << shapeName(shape);
  }
}

TEST(SyntheticTubeUnion, SegmentLeavingTheSurfaceIsNoHit)
{
  const Centerline c = segment({0, 0, 0}, {1, 0, 0}, 0.1, 0.2);
  const TubeUnion tubes(c);
  // From the side of the cone outwards, from a half ball outwards: no hit; through: hit.
  EXPECT_FALSE(tubes.segmentHits({0.5, 0.15 + 1e-9, 0}, {0.5, 3, 0}));
  EXPECT_FALSE(tubes.segmentHits({-0.1 - 1e-9, 0, 0}, {-3, 0, 0}));
  EXPECT_TRUE(tubes.segmentHits({0.5, 3, 0}, {0.5, -3, 0}));
  EXPECT_TRUE(tubes.segmentHits({-3, 0, 0}, {3, 0, 0}));
  // Passing just beside the thin end's half ball, then just through it.
  EXPECT_FALSE(tubes.segmentHits({-0.05, 0.101, -1}, {-0.05, 0.101, 1}));
  EXPECT_TRUE(tubes.segmentHits({-0.05, 0.08, -1}, {-0.05, 0.08, 1}));
  // Entirely inside.
  EXPECT_TRUE(tubes.segmentHits({0.4, 0, 0}, {0.6, 0.01, 0}));
  // Degenerate segment: a point inside or outside.
  EXPECT_TRUE(tubes.segmentHits({0.5, 0, 0}, {0.5, 0, 0}));
  EXPECT_FALSE(tubes.segmentHits({0.5, 1, 0}, {0.5, 1, 0}));
}
