/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * walkBranch on graphs laid by hand, where the nodes and arc lengths of every walk are
 * known exactly: it stops at another end, at a junction (which it includes and reports),
 * at the first node at or past its arc limit, and back at its start round a closed loop.
 */
#include <pcl_l1skeleton/graph/branch_walk.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
using pcl::l1skeleton::adjacency;
using pcl::l1skeleton::BranchWalk;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::walkBranch;
using unit::addChain;

TEST(WalkBranch, ToTheOtherEndWithTheArcLengthToEveryNode)
{
  Graph g;
  addChain(g, {0, 0, 0}, {4, 0, 0}, 5); // nodes 0..4, one apart
  const BranchWalk w = walkBranch(g, adjacency(g), 0, 1);
  EXPECT_EQ(w.nodes, (std::vector<int>{1, 2, 3, 4}));
  ASSERT_EQ(w.arc.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_DOUBLE_EQ(w.arc[k], static_cast<double>(k + 1));
  EXPECT_FALSE(w.reached_junction);
}

TEST(WalkBranch, FromAMiddleNodeAlongTheGivenEdge)
{
  Graph g;
  addChain(g, {0, 0, 0}, {4, 0, 0}, 5);
  const auto adj = adjacency(g);
  EXPECT_EQ(walkBranch(g, adj, 2, 1).nodes, (std::vector<int>{1, 0}));
  EXPECT_EQ(walkBranch(g, adj, 2, 3).nodes, (std::vector<int>{3, 4}));
}

TEST(WalkBranch, StopsAtAJunctionAndIncludesIt)
{
  Graph g;
  addChain(g, {0, 0, 0}, {3, 0, 0}, 4);      // 0..3; node 3 is the junction
  const int up = addChain(g, {3, 1, 0}, {3, 2, 0}, 2);
  const int down = addChain(g, {3, -1, 0}, {3, -2, 0}, 2);
  g.edges.push_back({3, up});
  g.edges.push_back({3, down});
  const BranchWalk w = walkBranch(g, adjacency(g), 0, 1);
  EXPECT_EQ(w.nodes, (std::vector<int>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(w.arc.back(), 3.0);
  EXPECT_TRUE(w.reached_junction);
}

TEST(WalkBranch, StopsAtTheFirstNodeAtOrPastItsArcLimit)
{
  Graph g;
  addChain(g, {0, 0, 0}, {8, 0, 0}, 9);
  const auto adj = adjacency(g);
  EXPECT_EQ(walkBranch(g, adj, 0, 1, 2.5).nodes, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(walkBranch(g, adj, 0, 1, 3.0).nodes, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(walkBranch(g, adj, 0, 1, 0.0).nodes, (std::vector<int>{1}));
  EXPECT_FALSE(walkBranch(g, adj, 0, 1, 2.5).reached_junction);
}

TEST(WalkBranch, RoundAClosedLoopBackToItsStart)
{
  Graph g;
  addChain(g, {0, 0, 0}, {3, 0, 0}, 4);
  addChain(g, {3, 1, 0}, {0, 1, 0}, 4); // 4..7
  g.edges.push_back({3, 4});
  g.edges.push_back({7, 0});
  const BranchWalk w = walkBranch(g, adjacency(g), 0, 1);
  EXPECT_EQ(w.nodes, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 0}));
  EXPECT_DOUBLE_EQ(w.arc.back(), 8.0);
  EXPECT_FALSE(w.reached_junction);
}

} // namespace

// A chain from an end (node 0) to a junction (node 3) with radii set by hand: the median is
// over the degree-2 nodes within reach only, never the end's or the junction's own.
TEST(TubeRadiusBehindEnd, MedianOfTheDegreeTwoNodesWithinReach)
{
  Graph g;
  addChain(g, {0, 0, 0}, {5, 0, 0}, 6); // 0..5, one apart; node 5 becomes a junction
  const int up = addChain(g, {5, 1, 0}, {5, 2, 0}, 2);
  const int down = addChain(g, {5, -1, 0}, {5, -2, 0}, 2);
  g.edges.push_back({5, up});
  g.edges.push_back({5, down});
  std::vector<double> radius(g.nodes.size(), 100.0); // the end, the junction, the arms
  radius[1] = 0.3;
  radius[2] = 0.1;
  radius[3] = 0.2;
  radius[4] = 0.9;
  const auto adj = adjacency(g);
  const BranchWalk w = walkBranch(g, adj, 0, 1);
  using pcl::l1skeleton::tubeRadiusBehindEnd;
  EXPECT_DOUBLE_EQ(tubeRadiusBehindEnd(w, adj, radius), 0.3);      // {0.1, 0.2, 0.3, 0.9}: upper middle
  EXPECT_DOUBLE_EQ(tubeRadiusBehindEnd(w, adj, radius, 3.0), 0.2); // {0.3, 0.1, 0.2}
  EXPECT_DOUBLE_EQ(tubeRadiusBehindEnd(w, adj, radius, 1.0), 0.3); // node 1 alone
  EXPECT_DOUBLE_EQ(tubeRadiusBehindEnd(w, adj, radius, 0.5), 0.0); // none within reach
  // A walk of the end's own neighbour only, which is the junction: no tube node at all.
  Graph stub;
  addChain(stub, {0, 0, 0}, {1, 0, 0}, 2);
  const int a = addChain(stub, {1, 1, 0}, {1, 2, 0}, 2);
  const int b = addChain(stub, {1, -1, 0}, {1, -2, 0}, 2);
  stub.edges.push_back({1, a});
  stub.edges.push_back({1, b});
  const auto stub_adj = adjacency(stub);
  EXPECT_DOUBLE_EQ(tubeRadiusBehindEnd(walkBranch(stub, stub_adj, 0, 1), stub_adj,
                                       std::vector<double>(stub.nodes.size(), 1.0)),
                   0.0);
}
