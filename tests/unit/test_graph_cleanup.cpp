/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * connectComponents on graphs laid by hand inside scanned tubes: pieces are joined by their
 * shortest gaps inside the shape, a ring traced in pieces gets its last gap closed too,
 * and pieces meeting at a junction are joined without a knot. mergeCloseJunctions on two
 * junctions a known branch length apart.
 */
#include <pcl_l1skeleton/common/grid_search.h>
#include <pcl_l1skeleton/graph/graph_cleanup.h>
#include <pcl_l1skeleton/graph/inside_test.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

namespace
{
using pcl::l1skeleton::connectComponents;
using pcl::l1skeleton::connectedComponents;
using pcl::l1skeleton::Edge;
using pcl::l1skeleton::GridSearch;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::independentLoops;
using pcl::l1skeleton::InsideTest;
using pcl::l1skeleton::NodeScales;
using pcl::l1skeleton::mergeCloseJunctions;
using pcl::l1skeleton::nodeDegrees;
using pcl::l1skeleton::Points;
using unit::addArc;
using unit::addChain;
using unit::kPi;

constexpr double kTube = 0.2;

// Uniform random points on the surface of a torus of major radius 1 and tube radius kTube.
Points
torusSurface(int count, std::uint64_t seed)
{
  unit::Random rng(seed);
  Points q;
  while (static_cast<int>(q.size()) < count) {
    const double u = 2.0 * kPi * rng.uniform(), v = 2.0 * kPi * rng.uniform();
    // Area element (1 + r cos v): rejection keeps the density uniform.
    if (rng.uniform() * (1.0 + kTube) > 1.0 + kTube * std::cos(v))
      continue;
    q.emplace_back((1.0 + kTube * std::cos(v)) * std::cos(u), (1.0 + kTube * std::cos(v)) * std::sin(u),
                   kTube * std::sin(v));
  }
  return q;
}

void
addTube(Points& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b, int count, unit::Random& rng)
{
  unit::addTubeSurface(q, a, b, kTube, count, rng);
}

NodeScales
uniformScales(const Graph& g, double h)
{
  return unit::uniformScales(g, kTube, h);
}

// The torus centerline at 5-degree steps, with nodes 0-1, 24-25 and 48-49 left out: three
// arcs of 22 nodes, separated by gaps of 15 degrees (0.26).
Graph
ringInThreePieces()
{
  Graph g;
  for (int piece = 0; piece < 3; ++piece)
    addArc(g, 1.0, 120 * piece + 10, 120 * piece + 115, 5);
  return g;
}

TEST(ConnectComponents, ARingTracedInPiecesGetsItsLoopBack)
{
  const Points q = torusSurface(20000, 7);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = ringInThreePieces();
  std::vector<int> component;
  ASSERT_EQ(connectedComponents(g, component), 3);
  // Two joins make one arc; the third gap lies between two ends of that arc, and the path
  // between them round the ring (6 - 0.26) is longer than 6 * max(0.2, 0.3 / 2) = 1.2.
  EXPECT_EQ(connectComponents(g, uniformScales(g, 0.3), inside, 6.0), 3);
  EXPECT_EQ(connectedComponents(g, component), 1);
  EXPECT_EQ(independentLoops(g), 1);
  EXPECT_EQ(g.edges.size(), g.nodes.size());
  for (const int d : pcl::l1skeleton::nodeDegrees(g))
    EXPECT_EQ(d, 2);
}

TEST(ConnectComponents, AGapIsNotClosedWhenTheWayRoundIsShort)
{
  // The same ring, but with a loop bound beyond its circumference: only the joins.
  const Points q = torusSurface(20000, 7);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = ringInThreePieces();
  EXPECT_EQ(connectComponents(g, uniformScales(g, 0.3), inside, 40.0), 2);
  std::vector<int> component;
  EXPECT_EQ(connectedComponents(g, component), 1);
  EXPECT_EQ(independentLoops(g), 0);
}

TEST(ConnectComponents, PiecesAtAJunctionJoinWithoutAKnot)
{
  // A Y of tubes from the origin; each arm's nodes stop 0.15 short of the joint, so the
  // three ends there are 0.26 apart, pairwise, and all within reach.
  unit::Random rng(11);
  Points q;
  const std::vector<Eigen::Vector3d> tips = {{0, 1.5, 0}, {1.3, -0.75, 0}, {-1.3, -0.75, 0}};
  for (const auto& tip : tips)
    addTube(q, Eigen::Vector3d::Zero(), tip, 6000, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g;
  for (const auto& tip : tips)
    addChain(g, 0.15 * tip.normalized(), tip, 12);
  std::vector<int> component;
  ASSERT_EQ(connectedComponents(g, component), 3);
  EXPECT_EQ(connectComponents(g, uniformScales(g, 0.3), inside, 6.0), 2);
  EXPECT_EQ(connectedComponents(g, component), 1);
  EXPECT_EQ(independentLoops(g), 0);
}

TEST(ConnectComponents, NoJoinAcrossEmptySpace)
{
  // Two parallel tubes 1.0 apart (0.6 of air between their surfaces), within the reach of
  // 2h = 1.2, but a segment between them leaves the shape.
  unit::Random rng(5);
  Points q;
  addTube(q, {0, 0, 0}, {2, 0, 0}, 8000, rng);
  addTube(q, {0, 1, 0}, {2, 1, 0}, 8000, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g;
  addChain(g, {0, 0, 0}, {2, 0, 0}, 11);
  addChain(g, {0, 1, 0}, {2, 1, 0}, 11);
  EXPECT_EQ(connectComponents(g, uniformScales(g, 0.6), inside, 6.0), 0);
  std::vector<int> component;
  EXPECT_EQ(connectedComponents(g, component), 2);
}

// Two junctions joined by a straight branch of the given length, each with two limbs of
// length 1 (five nodes each); every node has local radius 0.1.
Graph
twoJunctions(double length, NodeScales& scales)
{
  Graph g;
  const Eigen::Vector3d a(0.0, 0.0, 0.0), b(length, 0.0, 0.0);
  const int link = addChain(g, a, b, 3);
  for (const auto& [end, from] : {std::pair{a, link}, std::pair{b, link + 2}}) {
    for (const double side : {1.0, -1.0}) {
      const int first = addChain(g, end, end + Eigen::Vector3d(0.0, side, 0.0), 5);
      // The chain's first node is the junction itself: reuse it.
      g.nodes[static_cast<std::size_t>(first)] = end;
      for (Edge& e : g.edges)
        for (int& v : e)
          if (v == first)
            v = from;
    }
  }
  scales.radius.assign(g.nodes.size(), 0.1);
  scales.h.assign(g.nodes.size(), 0.2);
  return g;
}

int
junctionCount(const Graph& g)
{
  const std::vector<int> degree = nodeDegrees(g);
  return static_cast<int>(
      std::count_if(degree.begin(), degree.end(), [](int d) { return d >= 3; }));
}

TEST(MergeCloseJunctions, MergesBelowTheFactorTimesTheRadius)
{
  for (const auto& [length, factor, merged] :
       {std::tuple{0.15, 2.0, true}, std::tuple{0.25, 2.0, false}, std::tuple{0.15, 1.0, false},
        std::tuple{0.05, 1.0, true}}) {
    SCOPED_TRACE(::testing::Message() << "length " << length << ", factor " << factor);
    NodeScales scales;
    Graph g = twoJunctions(length, scales);
    ASSERT_EQ(junctionCount(g), 2);
    EXPECT_EQ(mergeCloseJunctions(g, scales, factor), merged ? 1 : 0);
    EXPECT_EQ(junctionCount(g), merged ? 1 : 2);
    if (merged) {
      // One junction of degree 4, at the mean of the two, still joined to all four limbs.
      const std::vector<int> degree = nodeDegrees(g);
      const auto hub = std::max_element(degree.begin(), degree.end()) - degree.begin();
      EXPECT_EQ(degree[static_cast<std::size_t>(hub)], 4);
      const Eigen::Vector3d& merged_at = g.nodes[static_cast<std::size_t>(hub)];
      EXPECT_LT((merged_at - Eigen::Vector3d(0.5 * length, 0.0, 0.0)).norm(), 1e-12);
      EXPECT_EQ(std::count(degree.begin(), degree.end(), 1), 4); // the four limbs' ends
    }
  }
}

} // namespace
