/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * joinEndsToBranches on graphs laid by hand inside scanned tubes: an end that stops short
 * of a corner is joined to the branch it runs into, and a stem short of its bar to the bar's
 * nearest node ahead of it; not across a stretch the data does not cover, not sideways into
 * a tube alongside, and not where the way round is short (a knot).
 */
#include <pcl_l1skeleton/common/grid_search.h>
#include <pcl_l1skeleton/graph/facing_ends.h>
#include <pcl_l1skeleton/graph/inside_test.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using pcl::l1skeleton::connectedComponents;
using pcl::l1skeleton::GridSearch;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::independentLoops;
using pcl::l1skeleton::InsideTest;
using pcl::l1skeleton::joinEndsToBranches;
using pcl::l1skeleton::joinFacingEnds;
using pcl::l1skeleton::nodeDegrees;
using pcl::l1skeleton::NodeScales;
using pcl::l1skeleton::Points;
using unit::hasEdge;

constexpr double kTube = 0.1;
// h = 0.4 at every node: the reach of a join is 0.8, the span of an end direction
// max(0.1, 0.2) = 0.2, and with the skeletonizer's loop factor of 6 a cycle shorter than
// 1.2 is a knot.
constexpr double kH = 0.4;
constexpr double kLoopFactor = 6.0;

// Points on the side of a cylinder of radius kTube around the segment a-b, about 2000 per
// unit of length.
void
addTube(Points& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b, unit::Random& rng)
{
  unit::addTubeSurface(q, a, b, kTube, static_cast<int>(2000.0 * (b - a).norm()), rng);
}

// A path through the corners, with nodes every 0.2 along each leg (one chain, two ends).
Graph
polyline(const std::vector<Eigen::Vector3d>& corners)
{
  Graph g;
  g.nodes.push_back(corners.front());
  for (std::size_t c = 1; c < corners.size(); ++c) {
    const Eigen::Vector3d &a = corners[c - 1], &b = corners[c];
    const int steps = static_cast<int>(std::lround((b - a).norm() / 0.2));
    for (int k = 1; k <= steps; ++k) {
      g.nodes.push_back(a + (b - a) * (static_cast<double>(k) / steps));
      const int n = static_cast<int>(g.nodes.size());
      g.edges.push_back({n - 2, n - 1});
    }
  }
  return g;
}

NodeScales
uniformScales(const Graph& g)
{
  return unit::uniformScales(g, kTube, kH);
}

// The square of tubes with corners (0,0), (2,0), (2,2), (0,2), traced as one path from
// (1.4,0) round to (2,0): the bottom side stops 0.6 short of the corner, where the path's
// other end comes down the right side. Node 0 is the end at (1.4,0), the last node the end
// at the corner.
Graph
squareOpenAtACorner()
{
  return polyline({{1.4, 0, 0}, {0, 0, 0}, {0, 2, 0}, {2, 2, 0}, {2, 0, 0}});
}

const std::vector<Eigen::Vector3d> kSquare = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};

Points
squareTubes(double bottom_to)
{
  unit::Random rng(3);
  Points q;
  addTube(q, kSquare[0], {bottom_to, 0, 0}, rng);
  for (std::size_t c = 1; c < 4; ++c)
    addTube(q, kSquare[c], kSquare[(c + 1) % 4], rng);
  return q;
}

TEST(JoinEndsToBranches, AnEndShortOfACornerJoinsTheBranchItRunsInto)
{
  const Points q = squareTubes(2.0);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = squareOpenAtACorner();
  const NodeScales scales = uniformScales(g);
  const int corner_end = static_cast<int>(g.nodes.size()) - 1;
  // The ends meet at a right angle: the corner's end does not face the other, so
  // joinFacingEnds leaves the gap open.
  Graph facing = g;
  EXPECT_EQ(joinFacingEnds(facing, scales, kLoopFactor), 0);
  ASSERT_EQ(independentLoops(g), 0);
  EXPECT_EQ(joinEndsToBranches(g, scales, inside, kLoopFactor), 1);
  // The nearest node ahead of (1.4,0) is the corner's end, 0.6 away.
  EXPECT_TRUE(hasEdge(g, 0, corner_end));
  EXPECT_EQ(independentLoops(g), 1);
  for (const int d : nodeDegrees(g))
    EXPECT_EQ(d, 2);
}

TEST(JoinEndsToBranches, NotAcrossAStretchTheDataDoesNotCover)
{
  // The bottom tube's points stop where its branch stops: between the end and the corner
  // there is nothing, as between two parts of a shape.
  const Points q = squareTubes(1.4);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = squareOpenAtACorner();
  EXPECT_EQ(joinEndsToBranches(g, uniformScales(g), inside, kLoopFactor), 0);
  EXPECT_EQ(independentLoops(g), 0);
}

TEST(JoinEndsToBranches, NotWhereTheWayRoundIsShort)
{
  // With a knot size beyond the square's perimeter (7.4 round the path), the cycle the
  // join would close is a knot.
  const Points q = squareTubes(2.0);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = squareOpenAtACorner();
  EXPECT_EQ(joinEndsToBranches(g, uniformScales(g), inside, 40.0), 0);
  EXPECT_EQ(independentLoops(g), 0);
}

TEST(JoinEndsToBranches, NotSidewaysIntoATubeAlongside)
{
  // Two legs whose tubes touch all along, from a hip at the origin: the feet are 0.2 apart
  // and the segment between them lies in the data, but each foot points along its own leg.
  unit::Random rng(7);
  Points q;
  addTube(q, {0, -0.1, 0}, {2, -0.1, 0}, rng);
  addTube(q, {0, 0.1, 0}, {2, 0.1, 0}, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = polyline({{2, -0.1, 0}, {0, -0.1, 0}, {0, 0.1, 0}, {2, 0.1, 0}});
  ASSERT_TRUE(inside.segmentInside(g.nodes.front(), kTube, g.nodes.back(), kTube));
  EXPECT_EQ(joinEndsToBranches(g, uniformScales(g), inside, kLoopFactor), 0);
  EXPECT_EQ(independentLoops(g), 0);
}

TEST(JoinEndsToBranches, AStemShortOfItsBarJoinsTheBarsNearestNodeAhead)
{
  // A T of tubes: the bar along y through the origin, the stem from (1.5,0) to the bar. The
  // stem's branch stops at (0.4,0), a piece apart from the bar's branch.
  unit::Random rng(5);
  Points q;
  addTube(q, {0, -1, 0}, {0, 1, 0}, rng);
  addTube(q, {1.5, 0, 0}, {0, 0, 0}, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = polyline({{0, -1, 0}, {0, 1, 0}});
  const Graph stem = polyline({{1.6, 0, 0}, {0.4, 0, 0}});
  const int offset = static_cast<int>(g.nodes.size());
  for (const auto& p : stem.nodes)
    g.nodes.push_back(p);
  for (const auto& e : stem.edges)
    g.edges.push_back({e[0] + offset, e[1] + offset});
  const int stem_end = static_cast<int>(g.nodes.size()) - 1;
  const int bar_middle = 5; // (0,0,0)
  ASSERT_LT((g.nodes[bar_middle] - Eigen::Vector3d::Zero()).norm(), 1e-12);
  std::vector<int> component;
  ASSERT_EQ(connectedComponents(g, component), 2);
  // Two pieces are always joined (there is no way round); the bar's end at (0,1) and the
  // stem's far end at (1.6,0) have nothing ahead of them.
  EXPECT_EQ(joinEndsToBranches(g, uniformScales(g), inside, kLoopFactor), 1);
  EXPECT_TRUE(hasEdge(g, stem_end, bar_middle));
  EXPECT_EQ(connectedComponents(g, component), 1);
  const std::vector<int> degree = nodeDegrees(g);
  EXPECT_EQ(std::count(degree.begin(), degree.end(), 3), 1);
  EXPECT_EQ(degree[static_cast<std::size_t>(bar_middle)], 3);
}

} // namespace
