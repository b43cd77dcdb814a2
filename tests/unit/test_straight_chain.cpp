/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * layChainInnerNodes, the layout shared by the joins of facing pieces and the recovered
 * tubes: inner nodes evenly spaced on the segment, radii interpolated, linked in order from
 * the start node, the last one returned for the caller's final edge.
 */
#include <pcl_l1skeleton/graph/straight_chain.h>

#include <gtest/gtest.h>

#include <vector>

namespace
{
using pcl::l1skeleton::Edge;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::layChainInnerNodes;

TEST(StraightChain, InnerNodesAreEvenlySpacedWithInterpolatedRadii)
{
  Graph g;
  g.nodes = {Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(5.0, 2.0, -1.0)};
  g.edges = {};
  std::vector<double> radius = {0.5, 0.1};
  const int last = layChainInnerNodes(g, radius, 0, g.nodes[0], radius[0], Eigen::Vector3d(5.0, 2.0, -1.0), 0.1, 4);
  // Three inner nodes (2, 3, 4) at a quarter, half and three quarters; the last returned.
  ASSERT_EQ(g.nodes.size(), 5u);
  ASSERT_EQ(radius.size(), 5u);
  EXPECT_EQ(last, 4);
  for (int k = 1; k <= 3; ++k) {
    const double t = k / 4.0; // exact in binary: the positions are exact too
    EXPECT_EQ(g.nodes[static_cast<std::size_t>(k + 1)], Eigen::Vector3d(1.0 + 4.0 * t, 2.0, 3.0 - 4.0 * t)) << k;
    EXPECT_DOUBLE_EQ(radius[static_cast<std::size_t>(k + 1)], 0.5 - 0.4 * t) << k;
  }
  // Linked in order from the start node; the final edge is the caller's.
  const std::vector<Edge> want = {{0, 2}, {2, 3}, {3, 4}};
  EXPECT_EQ(g.edges, want);
}

TEST(StraightChain, OneSegmentAddsNothing)
{
  for (const int segments : {1, 0, -3}) {
    Graph g;
    g.nodes = {Eigen::Vector3d::Zero()};
    std::vector<double> radius = {1.0};
    EXPECT_EQ(layChainInnerNodes(g, radius, 0, g.nodes[0], 1.0, Eigen::Vector3d::Ones(), 2.0, segments), 0);
    EXPECT_EQ(g.nodes.size(), 1u);
    EXPECT_EQ(radius.size(), 1u);
    EXPECT_TRUE(g.edges.empty());
  }
}
} // namespace
