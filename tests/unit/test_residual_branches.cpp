/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * distancesToSkeleton against a brute-force search, and recoverResidualBranches on scanned
 * tubes with exact axes: a rod with a short, capped twig that its skeleton passes by (the limb the
 * contraction cannot resolve); and the rod alone with noise, among outliers, with a bump, a
 * long lost tube or a flat fin, or with a skeleton that stops short of its end, which must
 * gain nothing.
 */
#include <pcl_l1skeleton/common/grid_search.h>
#include <pcl_l1skeleton/graph/inside_test.h>
#include <pcl_l1skeleton/graph/residual_branches.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
using pcl::l1skeleton::distancesToSkeleton;
using pcl::l1skeleton::nearestNodes;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::GridSearch;
using pcl::l1skeleton::InsideTest;
using pcl::l1skeleton::nodeDegrees;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::recoverResidualBranches;
using pcl::l1skeleton::SkeletonDistance;

constexpr double kRod = 0.1;   // the rod's radius, along z from 0 to 2
constexpr double kTwig = 0.08; // the twig's radius
constexpr double kTwigLength = 0.45;
constexpr double kH0 = 0.3;
const Eigen::Vector3d kJoint(0, 0, 1);
const Eigen::Vector3d kTwigDirection(std::sin(50.0 * unit::kPi / 180.0), 0, std::cos(50.0 * unit::kPi / 180.0));

double
segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double& t)
{
  const Eigen::Vector3d d = b - a;
  t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// The rod's surface and, when length > 0, that of a limb from the joint along direction where
// it is outside the rod (a union of two tubes), with a rounded tip when capped.
Points
rodWithLimb(unit::Random& rng, const Eigen::Vector3d& direction, double length, double radius,
            int count, bool capped)
{
  Points rod, limb, q;
  unit::addTubeSurface(rod, {0, 0, 0}, {0, 0, 2}, kRod, 6000, rng);
  const Eigen::Vector3d tip = kJoint + length * direction;
  if (length > 0.0)
    unit::addTubeSurface(limb, kJoint, tip, radius, count, rng);
  double t = 0.0;
  for (const Eigen::Vector3d& p : rod)
    if (!(length > 0.0) || segmentDistance(p, kJoint, tip, t) > radius)
      q.push_back(p);
  for (const Eigen::Vector3d& p : limb)
    if (std::hypot(p.x(), p.y()) > kRod)
      q.push_back(p);
  for (int j = 0; capped && j < count / 7; ++j) {
    Eigen::Vector3d v(rng.normal(), rng.normal(), rng.normal());
    v.normalize();
    q.push_back(tip + radius * (v.dot(direction) < 0.0 ? Eigen::Vector3d(-v) : v));
  }
  return q;
}

// The rod with the capped twig, or alone.
Points
rodWithTwig(unit::Random& rng, bool twig)
{
  return rodWithLimb(rng, kTwigDirection, twig ? kTwigLength : 0.0, kTwig, 1100, true);
}

// The rod's skeleton: nodes 0.05 apart along its axis, each with the rod's radius.
Graph
rodSkeleton(std::vector<double>& radius)
{
  Graph g;
  unit::addChain(g, {0, 0, 0}, {0, 0, 2}, 41);
  radius.assign(g.nodes.size(), kRod);
  return g;
}

TEST(DistancesToSkeleton, TheNearestNodesEdgesAgainstBruteForce)
{
  // A Y of chains and random points around it.
  Graph g;
  unit::addChain(g, {0, 0, 0}, {0, 0, 1}, 11);
  const int arm = unit::addChain(g, {0.05, 0, 1.05}, {0.6, 0, 1.6}, 8);
  g.edges.push_back({10, arm});
  g.nodes.emplace_back(2, 2, 2); // a node without edges counts as a point
  unit::Random rng(7);
  Points q;
  std::vector<int> which;
  for (int j = 0; j < 3000; ++j) {
    q.emplace_back(rng.uniform(-0.5, 2.5), rng.uniform(-0.5, 2.5), rng.uniform(-0.5, 2.5));
    if (j % 3 != 1)
      which.push_back(j);
  }
  const std::vector<std::vector<int>> adj = pcl::l1skeleton::adjacency(g);
  for (const int threads : {1, 2}) {
    const std::vector<SkeletonDistance> got =
        distancesToSkeleton(g, q, &which, nearestNodes(q, which, g.nodes, 0.2, threads), threads);
    ASSERT_EQ(got.size(), which.size());
    for (std::size_t k = 0; k < which.size(); ++k) {
      const Eigen::Vector3d& p = q[static_cast<std::size_t>(which[k])];
      std::size_t v = 0;
      for (std::size_t w = 1; w < g.nodes.size(); ++w)
        if ((g.nodes[w] - p).norm() < (g.nodes[v] - p).norm())
          v = w;
      double best = (g.nodes[v] - p).norm();
      int node = static_cast<int>(v);
      for (const int w : adj[v]) {
        double t = 0.0;
        const double d = segmentDistance(p, g.nodes[v], g.nodes[static_cast<std::size_t>(w)], t);
        if (d < best) {
          best = d;
          node = t <= 0.5 ? static_cast<int>(v) : w;
        }
      }
      EXPECT_NEAR(std::sqrt(got[k].sqr_distance), best, 1e-12) << k;
      EXPECT_EQ(got[k].node, node) << k;
    }
  }
}

TEST(DistancesToSkeleton, InfiniteWithoutNodes)
{
  const Points q{{0, 0, 0}, {1, 1, 1}};
  const std::vector<int> which{0, 1};
  const std::vector<SkeletonDistance> got =
      distancesToSkeleton(Graph{}, q, &which, nearestNodes(q, which, Points{}, 0.1, 1), 1);
  ASSERT_EQ(got.size(), 2u);
  for (const SkeletonDistance& d : got) {
    EXPECT_TRUE(std::isinf(d.sqr_distance));
    EXPECT_EQ(d.node, -1);
  }
}

TEST(RecoverResidualBranches, ATwigTheSkeletonPassesBy)
{
  unit::Random rng(31);
  const Points q = rodWithTwig(rng, true);
  std::vector<double> radius;
  Graph g = rodSkeleton(radius);
  const Points rod_nodes = g.nodes;
  const std::size_t old_nodes = g.nodes.size();
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  ASSERT_EQ(recoverResidualBranches(g, radius, q, search, inside, kH0, 0.5 * kH0, 0.5 * kH0, 1), 1);
  ASSERT_GT(g.nodes.size(), old_nodes);
  ASSERT_EQ(radius.size(), g.nodes.size());
  // One branch: it grows from a rod node near the joint to a free end near the twig's.
  const std::vector<int> degree = nodeDegrees(g);
  int junction = -1, end = -1;
  for (std::size_t v = 0; v < g.nodes.size(); ++v) {
    if (v < old_nodes && degree[v] == 3)
      junction = static_cast<int>(v);
    if (v >= old_nodes && degree[v] == 1)
      end = static_cast<int>(v);
  }
  ASSERT_GE(junction, 0);
  ASSERT_GE(end, 0);
  // Within one and a half rod radii of the joint: its axis, traced back from the twig's far
  // part, meets the rod's there (the rod node nearest to that part lies 0.25 up the rod).
  EXPECT_NEAR(g.nodes[static_cast<std::size_t>(junction)].z(), kJoint.z(), 1.5 * kRod);
  const Eigen::Vector3d twig_end = kJoint + kTwigLength * kTwigDirection;
  EXPECT_LT((g.nodes[static_cast<std::size_t>(end)] - twig_end).norm(), kTwig);
  // Its nodes outside the rod lie on the twig's axis, within three quarters of its radius.
  for (std::size_t v = old_nodes; v < g.nodes.size(); ++v) {
    if (std::hypot(g.nodes[v].x(), g.nodes[v].y()) < kRod)
      continue;
    double t = 0.0;
    EXPECT_LT(segmentDistance(g.nodes[v], kJoint, twig_end, t), 0.75 * kTwig) << v;
  }
  // The rod's own nodes did not move.
  for (std::size_t v = 0; v < old_nodes; ++v)
    EXPECT_EQ(g.nodes[v], rod_nodes[v]);
}

TEST(RecoverResidualBranches, TheSameBranchWithAnyNumberOfThreads)
{
  unit::Random rng(32);
  const Points q = rodWithTwig(rng, true);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  std::vector<double> r1, r2;
  Graph g1 = rodSkeleton(r1), g2 = rodSkeleton(r2);
  EXPECT_EQ(recoverResidualBranches(g1, r1, q, search, inside, kH0, 0.5 * kH0, 0.5 * kH0, 1), 1);
  EXPECT_EQ(recoverResidualBranches(g2, r2, q, search, inside, kH0, 0.5 * kH0, 0.5 * kH0, 2), 1);
  EXPECT_EQ(g1.nodes, g2.nodes);
  EXPECT_EQ(g1.edges, g2.edges);
  EXPECT_EQ(r1, r2);
}

TEST(RecoverResidualBranches, NothingOnANoisyRod)
{
  // Noise of a fifth of the radius: the surface still lies within 2 radii of the axis.
  unit::Random rng(33);
  Points q = rodWithTwig(rng, false);
  for (Eigen::Vector3d& p : q)
    p += 0.02 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
  std::vector<double> radius;
  Graph g = rodSkeleton(radius);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  EXPECT_EQ(recoverResidualBranches(g, radius, q, search, inside, kH0, 0.5 * kH0, 0.5 * kH0, 1), 0);
  EXPECT_EQ(g.nodes.size(), 41u);
}

TEST(RecoverResidualBranches, NothingForOutliers)
{
  // Outliers everywhere around the rod are residual, but too sparse to be a limb.
  unit::Random rng(34);
  Points q = rodWithTwig(rng, false);
  for (int j = 0; j < 400; ++j)
    q.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 2));
  std::vector<double> radius;
  Graph g = rodSkeleton(radius);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  EXPECT_EQ(recoverResidualBranches(g, radius, q, search, inside, kH0, 0.5 * kH0, 0.5 * kH0, 1), 0);
  EXPECT_EQ(g.nodes.size(), 41u);
}

TEST(RecoverResidualBranches, NothingForABumpOrALongLostTube)
{
  // A stub as long as the rod is thick is a bump; a limb longer than 2 h0 is not one the
  // contraction misses (recoverUncoveredTubes' case), so it is left alone here.
  for (const double length : {0.12, 0.9}) {
    unit::Random rng(35);
    const Points q = rodWithLimb(rng, Eigen::Vector3d::UnitX(), length, kTwig,
                                 static_cast<int>(2400 * length), false);
    std::vector<double> radius;
    Graph g = rodSkeleton(radius);
    const GridSearch search(q, 0.05);
    const InsideTest inside(search);
    EXPECT_EQ(recoverResidualBranches(g, radius, q, search, inside, kH0, 0.5 * kH0, 0.5 * kH0, 1), 0)
        << length;
  }
}

TEST(RecoverResidualBranches, NothingForAFlatFin)
{
  // A flat strip standing out of the rod, as dense as its surface: residual and linked, but
  // its points lie in a plane through its axis, not round it.
  unit::Random rng(36);
  Points q = rodWithTwig(rng, false);
  for (int j = 0; j < 600; ++j)
    q.emplace_back(rng.uniform(kRod, kRod + 0.3), 0.0, rng.uniform(0.95, 1.05));
  std::vector<double> radius;
  Graph g = rodSkeleton(radius);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  EXPECT_EQ(recoverResidualBranches(g, radius, q, search, inside, kH0, 0.5 * kH0, 0.5 * kH0, 1), 0);
}

TEST(RecoverResidualBranches, NothingAlongAnEdgesOwnLine)
{
  // The skeleton stops 0.5 short of the rod's end: the rest of the rod is residual, but along
  // the line of the last edge it is that tube, not a limb (extendTips' case).
  unit::Random rng(37);
  const Points q = rodWithTwig(rng, false);
  Graph g;
  unit::addChain(g, {0, 0, 0}, {0, 0, 1.5}, 31);
  std::vector<double> radius(g.nodes.size(), kRod);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  EXPECT_EQ(recoverResidualBranches(g, radius, q, search, inside, kH0, 0.5 * kH0, 0.5 * kH0, 1), 0);
}

} // namespace
