/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * nearestNodes, assignPointsToNodes and surfaceContacts against brute force: each point has
 * its nearest node, goes to it within that node's limit, and each pair of nodes counts the
 * pairs of their points closer than eps, whatever the thread count.
 */
#include <pcl_l1skeleton/graph/surface_adjacency.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <map>
#include <utility>
#include <vector>

namespace
{
using pcl::l1skeleton::Edge;
using pcl::l1skeleton::Points;

TEST(SurfaceAdjacency, PointsGoToTheirNearestNodeWithinItsLimit)
{
  const Points points = unit::boxCloud(3000, -1.0, 1.0, 1);
  const Points nodes = unit::boxCloud(40, -1.0, 1.0, 2);
  unit::Random rng(3);
  std::vector<double> limit(nodes.size());
  for (auto& l : limit)
    l = rng.uniform(0.05, 0.5);
  // The cell is the caller's choice of speed only: far finer than the node spacing (a sparse
  // grid of mostly empty cells), about it, and one cell for everything give one answer.
  for (const auto& [cell, threads] :
       std::vector<std::pair<double, int>>{{0.2, 1}, {0.2, 2}, {0.2, 3}, {0.01, 2}, {3.0, 2}}) {
    SCOPED_TRACE(cell);
    const auto got = pcl::l1skeleton::assignPointsToNodes(points, nodes, limit, cell, threads);
    ASSERT_EQ(got.size(), points.size());
    for (std::size_t j = 0; j < points.size(); ++j) {
      std::size_t best = 0;
      for (std::size_t v = 1; v < nodes.size(); ++v)
        if ((nodes[v] - points[j]).squaredNorm() < (nodes[best] - points[j]).squaredNorm())
          best = v;
      const bool within = (nodes[best] - points[j]).norm() <= limit[best];
      EXPECT_EQ(got[j], within ? static_cast<int>(best) : -1) << j;
    }
  }
}

TEST(SurfaceAdjacency, NearestNodesAtAnyDistanceAndNoneWithoutNodes)
{
  const Points points = unit::boxCloud(2000, -3.0, 3.0, 4);
  Points nodes = unit::boxCloud(30, -0.5, 0.5, 5);
  nodes.push_back(nodes[7]); // a twin: the tie goes to the lower index
  for (const int threads : {1, 2}) {
    const auto got = pcl::l1skeleton::nearestNodes(points, nodes, 0.3, threads);
    ASSERT_EQ(got.size(), points.size());
    for (std::size_t j = 0; j < points.size(); ++j) {
      std::size_t best = 0;
      for (std::size_t v = 1; v < nodes.size(); ++v)
        if ((nodes[v] - points[j]).squaredNorm() < (nodes[best] - points[j]).squaredNorm())
          best = v;
      EXPECT_EQ(got[j].node, static_cast<int>(best)) << j;
      EXPECT_NEAR(got[j].sqr_distance, (nodes[best] - points[j]).squaredNorm(), 1e-12) << j;
    }
    // The limits of assignPointsToNodes, applied to them, are assignPointsToNodes.
    const std::vector<double> limit(nodes.size(), 1.5);
    EXPECT_EQ(pcl::l1skeleton::nodesWithinLimits(got, limit),
              pcl::l1skeleton::assignPointsToNodes(points, nodes, limit, 0.3, threads));
  }
  const auto none = pcl::l1skeleton::nearestNodes(points, Points{}, 0.3, 1);
  ASSERT_EQ(none.size(), points.size());
  EXPECT_EQ(none[0].node, -1);
  EXPECT_EQ(pcl::l1skeleton::nodesWithinLimits(none, {}), std::vector<int>(points.size(), -1));
}

TEST(SurfaceAdjacency, NearestNodesOfAListAreThoseOfItsPoints)
{
  // A list out of order, with a repeat: entry k is the all-points result at which[k].
  const Points points = unit::boxCloud(2000, -3.0, 3.0, 6);
  const Points nodes = unit::boxCloud(40, -1.0, 1.0, 8);
  std::vector<int> which;
  for (int j = 1999; j >= 0; j -= 3)
    which.push_back(j);
  which.push_back(which.front());
  for (const int threads : {1, 2}) {
    const auto all = pcl::l1skeleton::nearestNodes(points, nodes, 0.3, threads);
    const auto listed = pcl::l1skeleton::nearestNodes(points, which, nodes, 0.7, threads);
    ASSERT_EQ(listed.size(), which.size());
    for (std::size_t k = 0; k < which.size(); ++k) {
      const auto& want = all[static_cast<std::size_t>(which[k])];
      EXPECT_EQ(listed[k].node, want.node) << k;
      EXPECT_EQ(listed[k].sqr_distance, want.sqr_distance) << k;
    }
  }
  EXPECT_TRUE(pcl::l1skeleton::nearestNodes(points, std::vector<int>{}, nodes, 0.3, 1).empty());
  const auto none = pcl::l1skeleton::nearestNodes(points, which, Points{}, 0.3, 1);
  ASSERT_EQ(none.size(), which.size());
  EXPECT_EQ(none.back().node, -1);
}

// Brute-force contacts: every pair of points closer than eps, of two different nodes.
std::map<Edge, int>
bruteForceContacts(const Points& points, const std::vector<int>& node_of, double eps)
{
  std::map<Edge, int> want;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const int a = node_of[i], b = node_of[j];
      if (a >= 0 && b >= 0 && a != b && (points[i] - points[j]).norm() <= eps)
        ++want[{std::min(a, b), std::max(a, b)}];
    }
  return want;
}

void
expectContacts(const Points& points, const std::vector<int>& node_of, double eps,
               const std::map<Edge, int>& want)
{
  for (const int threads : {1, 2, 4}) {
    const auto got = pcl::l1skeleton::surfaceContacts(points, node_of, eps, threads);
    ASSERT_EQ(got.size(), want.size()) << threads;
    auto w = want.begin();
    for (const auto& c : got) {
      EXPECT_EQ(c.nodes, w->first);
      EXPECT_EQ(c.count, w->second);
      ++w;
    }
  }
}

TEST(SurfaceAdjacency, ContactsCountThePointPairsOfTwoNodes)
{
  // More points than one block of the scan, so that counts are summed across blocks.
  const Points points = unit::boxCloud(9000, -1.0, 1.0, 4);
  const Points nodes = unit::boxCloud(25, -1.0, 1.0, 5);
  const std::vector<double> limit(nodes.size(), 0.6);
  const auto node_of = pcl::l1skeleton::assignPointsToNodes(points, nodes, limit, 0.2, 1);
  const double eps = 0.06;
  const auto want = bruteForceContacts(points, node_of, eps);
  ASSERT_GT(want.size(), 20u);
  expectContacts(points, node_of, eps, want);
}

TEST(SurfaceAdjacency, ContactsOfNodesFarCloserThanEps)
{
  // A thin wire whose nodes stand 0.005 apart while points touch within 0.1: every point
  // touches points of about forty other nodes, and a node's points span several blocks.
  unit::Random rng(8);
  Points points;
  for (int i = 0; i < 9000; ++i)
    points.emplace_back(rng.uniform(0.0, 2.0), 0.01 * rng.normal(), 0.01 * rng.normal());
  Points nodes;
  for (int v = 0; v < 400; ++v)
    nodes.emplace_back(0.005 * v, 0.0, 0.0);
  const std::vector<double> limit(nodes.size(), 0.1);
  auto node_of = pcl::l1skeleton::assignPointsToNodes(points, nodes, limit, 0.05, 1);
  for (std::size_t j = 0; j < node_of.size(); j += 97)
    node_of[j] = -1; // points no node takes are in no contact
  const double eps = 0.1;
  const auto want = bruteForceContacts(points, node_of, eps);
  ASSERT_GT(want.size(), 400u * 15u); // each pair once: twenty per node
  expectContacts(points, node_of, eps, want);
}

} // namespace
