/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * joinFacingEnds and freeEndDirection on graphs laid by hand: pieces of one branch on
 * either side of a gap in the data are joined, and so are the ends of one ring's arc; ends
 * side by side, ends turned away, ends out of reach and ends whose way round is short (a
 * knot) are not. dropDoubledTips: a branch that traces another's tube a second time, from
 * its junction or hugging it, is cut back; a corner, a T, a hook, an end out of touch and
 * an end touching its own branch a short way back stay.
 */
#include <pcl_l1skeleton/graph/facing_ends.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using pcl::l1skeleton::connectedComponents;
using pcl::l1skeleton::Edge;
using pcl::l1skeleton::freeEndDirection;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::independentLoops;
using pcl::l1skeleton::joinFacingEnds;
using pcl::l1skeleton::joinFacingPieces;
using pcl::l1skeleton::dropDoubledTips;
using pcl::l1skeleton::nodeDegrees;
using pcl::l1skeleton::NodeScales;
using unit::addArc;
using unit::addChain;
using unit::hasEdge;
using unit::kPi;

// The hole rule's factor, as the skeletonizer passes it: cycles shorter than 6 scales
// (6 * 0.15 = 0.9 with the scales below) are knots.
constexpr double kLoopFactor = 6.0;

// Radius 0.1 and h = 0.3 at every node: the reach of a join is 0.6 and the span of an end
// direction max(0.1, 0.15) = 0.15.
NodeScales
uniformScales(const Graph& g)
{
  NodeScales s;
  s.radius.assign(g.nodes.size(), 0.1);
  s.h.assign(g.nodes.size(), 0.3);
  return s;
}

int
components(const Graph& g)
{
  std::vector<int> component;
  return connectedComponents(g, component);
}

TEST(FreeEndDirection, OverASpanPastAHook)
{
  // A straight chain along x whose last node hooks sideways.
  Graph g;
  addChain(g, {0, 0, 0}, {3, 0, 0}, 4);
  g.nodes.emplace_back(3.1, 0.3, 0.0);
  g.edges.push_back({3, 4});
  const auto adj = pcl::l1skeleton::adjacency(g);
  // Over a span of 1: the walk passes (3,0,0) at 0.316 and stops at (2,0,0) at 1.316.
  const Eigen::Vector3d far = freeEndDirection(g, adj, 4, 1.0);
  const Eigen::Vector3d expected_far = Eigen::Vector3d(1.1, 0.3, 0.0).normalized();
  EXPECT_NEAR((far - expected_far).norm(), 0.0, 1e-12);
  // Over a span shorter than the last edge: the last edge alone, the hook.
  const Eigen::Vector3d near = freeEndDirection(g, adj, 4, 0.1);
  const Eigen::Vector3d expected_near = Eigen::Vector3d(0.1, 0.3, 0.0).normalized();
  EXPECT_NEAR((near - expected_near).norm(), 0.0, 1e-12);
  // The other end points the other way.
  EXPECT_NEAR((freeEndDirection(g, adj, 0, 1.5) - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(FreeEndDirection, StopsAtAJunction)
{
  // A short arm (0.5 long) from a junction at the origin; two long arms go on from it.
  Graph g;
  addChain(g, {0.5, 0, 0}, {0, 0, 0}, 3); // nodes 0, 1, 2 (2 is the junction)
  const int up = addChain(g, {0, 0.25, 0}, {0, 2, 0}, 8);
  const int down = addChain(g, {0, -0.25, 0}, {0, -2, 0}, 8);
  g.edges.push_back({2, up});
  g.edges.push_back({2, down});
  const auto adj = pcl::l1skeleton::adjacency(g);
  ASSERT_EQ(adj[2].size(), 3u);
  // A span of 3 would walk on into an arm; the branch ends at the junction.
  EXPECT_NEAR((freeEndDirection(g, adj, 0, 3.0) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(FreeEndDirection, ZeroWithoutAnEdge)
{
  Graph g;
  g.nodes.emplace_back(1.0, 2.0, 3.0);
  const auto adj = pcl::l1skeleton::adjacency(g);
  EXPECT_EQ(freeEndDirection(g, adj, 0, 1.0), Eigen::Vector3d::Zero());
}

TEST(JoinFacingEnds, PiecesOnEitherSideOfAGap)
{
  Graph g;
  addChain(g, {0, 0, 0}, {1, 0, 0}, 11);   // nodes 0..10
  addChain(g, {1.4, 0, 0}, {2.4, 0, 0}, 11); // nodes 11..21
  ASSERT_EQ(components(g), 2);
  EXPECT_EQ(joinFacingEnds(g, uniformScales(g), kLoopFactor), 1);
  EXPECT_TRUE(hasEdge(g, 10, 11));
  EXPECT_EQ(components(g), 1);
  EXPECT_EQ(independentLoops(g), 0);
}

TEST(JoinFacingEnds, NotBeyondReach)
{
  // The same pieces 0.7 apart: more than 2h = 0.6.
  Graph g;
  addChain(g, {0, 0, 0}, {1, 0, 0}, 11);
  addChain(g, {1.7, 0, 0}, {2.7, 0, 0}, 11);
  EXPECT_EQ(joinFacingEnds(g, uniformScales(g), kLoopFactor), 0);
  EXPECT_EQ(components(g), 2);
}

TEST(JoinFacingEnds, NotSideBySide)
{
  // Two parallel rods 0.3 apart: their ends point the same way, across the gap at 90 deg.
  Graph g;
  addChain(g, {0, 0, 0}, {1, 0, 0}, 11);
  addChain(g, {0, 0.3, 0}, {1, 0.3, 0}, 11);
  EXPECT_EQ(joinFacingEnds(g, uniformScales(g), kLoopFactor), 0);
  EXPECT_EQ(components(g), 2);
}

// A piece along x ending at the origin, and a piece whose end lies 0.3 from the origin at
// `angle` degrees from the x axis and which points straight back at the origin.
Graph
endsAtAnAngle(double angle)
{
  Graph g;
  addChain(g, {-1, 0, 0}, {0, 0, 0}, 11); // node 10 is its end
  const Eigen::Vector3d u(std::cos(angle * kPi / 180.0), std::sin(angle * kPi / 180.0), 0.0);
  addChain(g, 0.3 * u, 1.3 * u, 11); // node 11 is its end
  return g;
}

TEST(JoinFacingEnds, TheGapMayTurnFromAnEndBy70Degrees)
{
  // The second end faces the first exactly; the first sees the gap at the angle.
  Graph turned = endsAtAnAngle(65.0);
  EXPECT_EQ(joinFacingEnds(turned, uniformScales(turned), kLoopFactor), 1);
  EXPECT_TRUE(hasEdge(turned, 10, 11));
  Graph too_far = endsAtAnAngle(75.0);
  EXPECT_EQ(joinFacingEnds(too_far, uniformScales(too_far), kLoopFactor), 0);
  EXPECT_EQ(components(too_far), 2);
}

TEST(JoinFacingEnds, ArmsWhoseJointTheScannerMissed)
{
  // Two arms on one line whose ends near the joint are gone: the free ends there, 0.3
  // apart, face each other and are joined; the tips, 2.6 apart, are out of reach.
  Graph g;
  addChain(g, {0.15, 0, 0}, {1.3, 0, 0}, 11);
  addChain(g, {-0.15, 0, 0}, {-1.3, 0, 0}, 11);
  EXPECT_EQ(joinFacingEnds(g, uniformScales(g), kLoopFactor), 1);
  EXPECT_TRUE(hasEdge(g, 0, 11));
  EXPECT_EQ(components(g), 1);
}

TEST(JoinFacingEnds, NotTheTipsOfAV)
{
  // Two arms converging towards their tips, which end 0.3 apart, each pointing along its
  // own arm (84 degrees off the gap between them); their other ends are 0.5 apart and
  // point away from each other.
  Graph v;
  addChain(v, {0, 0, 0}, {1, 0.1, 0}, 11);
  addChain(v, {0, 0.5, 0}, {1, 0.4, 0}, 11);
  EXPECT_EQ(joinFacingEnds(v, uniformScales(v), kLoopFactor), 0);
  EXPECT_EQ(components(v), 2);
}

TEST(JoinFacingEnds, OneJoinPerPairOfComponentsShortestFirst)
{
  // A ring of radius 1 at 5-degree steps in two arcs, with gaps of 10 and 15 degrees: the
  // shorter gap joins the arcs, and the other then closes the ring, whose way round (about
  // 6) is far more than 6 scales (0.9) and 4 times the gap.
  Graph g;
  // Ends at 0 and 170 degrees, and at 180 and 345: gaps of 10 (170-180) and 15 (345-360).
  const int a = addArc(g, 1.0, 0, 170, 5);
  const int b = addArc(g, 1.0, 180, 345, 5);
  const int a_last = b - 1, b_last = static_cast<int>(g.nodes.size()) - 1;
  ASSERT_EQ(components(g), 2);
  std::vector<Edge> joins{{0, 1}}; // cleared by the call
  EXPECT_EQ(joinFacingEnds(g, uniformScales(g), kLoopFactor, &joins), 2);
  EXPECT_TRUE(hasEdge(g, a_last, b));
  EXPECT_TRUE(hasEdge(g, b_last, a));
  EXPECT_EQ(components(g), 1);
  EXPECT_EQ(independentLoops(g), 1);
  // The joins it reports, in the order it chose them: the shorter gap first.
  EXPECT_EQ(joins, (std::vector<Edge>{{std::min(a_last, b), std::max(a_last, b)},
                                      {std::min(a, b_last), std::max(a, b_last)}}));
}

/** An arc of radius r at 10-degree steps from `from` to `to` degrees, in the xy plane. */
Graph
arcGraph(double r, int from, int to)
{
  Graph g;
  addArc(g, r, from, to, 10);
  return g;
}

TEST(JoinFacingEnds, AnArcOfARingIsClosedAcrossItsGap)
{
  // One piece: a ring of radius 1 with a gap of 20 degrees (0.35 long) where the scan saw
  // nothing. The way round (5.9) makes it a hole.
  Graph g = arcGraph(1.0, 0, 340);
  const int last = static_cast<int>(g.nodes.size()) - 1;
  EXPECT_EQ(joinFacingEnds(g, uniformScales(g), kLoopFactor), 1);
  EXPECT_TRUE(hasEdge(g, 0, last));
  EXPECT_EQ(independentLoops(g), 1);
}

TEST(JoinFacingEnds, ASmallArcIsAKnotAndStaysOpen)
{
  // The same arc at radius 0.1: the ends face each other 0.035 apart, but the way round
  // (0.59) is shorter than 6 scales (0.9): the cycle would be a knot, not a hole.
  Graph g = arcGraph(0.1, 0, 340);
  EXPECT_EQ(joinFacingEnds(g, uniformScales(g), kLoopFactor), 0);
  EXPECT_EQ(independentLoops(g), 0);
  // Where the way round is long enough in scales but under 4 times the gap, neither.
  Graph wide = arcGraph(0.3, 0, 270); // gap 0.42, way round 1.41 < 4 * 0.42
  EXPECT_EQ(joinFacingEnds(wide, uniformScales(wide), kLoopFactor), 0);
}

TEST(JoinFacingEnds, AStraightBranchIsLeftAsItIs)
{
  Graph g;
  addChain(g, {0, 0, 0}, {1, 0, 0}, 11);
  const Graph before = g;
  EXPECT_EQ(joinFacingEnds(g, uniformScales(g), kLoopFactor), 0);
  EXPECT_EQ(g.edges, before.edges);
}

// A square cell of side 2 traced as one branch from a tail at (-1, 0) round to (0, gap):
// its last end lies gap below node 10, the corner at the origin that the branch passed
// first. Nodes 0..10 are the tail, 10..30 the bottom, then the right side, the top and the
// left side down to the end.
Graph
cellWithAnOpenCorner(double gap)
{
  Graph g;
  addChain(g, {-1, 0, 0}, {0, 0, 0}, 11);
  // count more nodes on the segment from the last node to `to`, chained on.
  const auto extend = [&](const Eigen::Vector3d& to, int count) {
    const Eigen::Vector3d from = g.nodes.back();
    for (int i = 1; i <= count; ++i) {
      g.nodes.push_back(from + (to - from) * (static_cast<double>(i) / count));
      const int v = static_cast<int>(g.nodes.size()) - 1;
      g.edges.push_back({v - 1, v});
    }
  };
  extend({2, 0, 0}, 20);
  extend({2, 2, 0}, 20);
  extend({0, 2, 0}, 20);
  extend({0, gap, 0}, 20);
  return g;
}

// The Y of the next tests: the trunk from the junction at the origin down to (0, -1), nodes
// 0..10; arms to (-1, 1) and (1, 1) from (-0.1, 0.1) and (0.1, 0.1). Returns the first node
// of the left arm.
int
addY(Graph& g)
{
  addChain(g, {0, 0, 0}, {0, -1, 0}, 11);
  const int left = addChain(g, {-0.1, 0.1, 0}, {-1, 1, 0}, 10);
  const int right = addChain(g, {0.1, 0.1, 0}, {1, 1, 0}, 10);
  g.edges.push_back({0, left});
  g.edges.push_back({0, right});
  return left;
}

// A chain of the points from `from` (a node of g), its last point a free end.
int
addBranch(Graph& g, int from, const std::vector<Eigen::Vector3d>& points)
{
  const int first = static_cast<int>(g.nodes.size());
  int previous = from;
  for (const auto& p : points) {
    g.nodes.push_back(p);
    const int v = static_cast<int>(g.nodes.size()) - 1;
    g.edges.push_back({previous, v});
    previous = v;
  }
  return first;
}

TEST(JoinFacingPieces, AGapIsLaidWithNodesAtTheSpacing)
{
  // The pieces of PiecesOnEitherSideOfAGap, radii 0.1 and 0.2, at the scale h = 0.3: the
  // gap of 0.4 gets 3 nodes 0.1 apart (spacing 0.12), their radius interpolated.
  Graph g;
  addChain(g, {0, 0, 0}, {1, 0, 0}, 11);
  addChain(g, {1.4, 0, 0}, {2.4, 0, 0}, 11);
  std::vector<double> radius(11, 0.1);
  radius.resize(22, 0.2);
  const std::size_t edges = g.edges.size();
  EXPECT_EQ(joinFacingPieces(g, radius, 0.3, 0.12), 1);
  EXPECT_EQ(components(g), 1);
  EXPECT_EQ(independentLoops(g), 0);
  ASSERT_EQ(g.nodes.size(), 25u);
  ASSERT_EQ(radius.size(), 25u);
  EXPECT_EQ(g.edges.size(), edges + 4);
  for (int k = 0; k < 3; ++k) {
    const auto v = static_cast<std::size_t>(22 + k);
    EXPECT_NEAR((g.nodes[v] - Eigen::Vector3d(1.1 + 0.1 * k, 0, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(radius[v], 0.125 + 0.025 * k, 1e-12);
  }
  EXPECT_TRUE(hasEdge(g, 10, 22));
  EXPECT_TRUE(hasEdge(g, 22, 23));
  EXPECT_TRUE(hasEdge(g, 23, 24));
  EXPECT_TRUE(hasEdge(g, 24, 11));
  for (const int degree : nodeDegrees(g))
    EXPECT_LE(degree, 2);
}

TEST(JoinFacingPieces, OnlyPiecesFacingWithinReach)
{
  // Beyond 2h; side by side; and one piece, whose ends face each other across a ring's
  // gap (joinFacingEnds would close it): nothing is joined, nothing added.
  const auto unchanged = [](Graph g, double h) {
    std::vector<double> radius(g.nodes.size(), 0.1);
    const Graph before = g;
    EXPECT_EQ(joinFacingPieces(g, radius, h, 0.1), 0);
    EXPECT_EQ(g.nodes.size(), before.nodes.size());
    EXPECT_EQ(g.edges.size(), before.edges.size());
    EXPECT_EQ(radius.size(), before.nodes.size());
  };
  Graph far;
  addChain(far, {0, 0, 0}, {1, 0, 0}, 11);
  addChain(far, {1.7, 0, 0}, {2.7, 0, 0}, 11);
  unchanged(far, 0.3);
  Graph beside;
  addChain(beside, {0, 0, 0}, {1, 0, 0}, 11);
  addChain(beside, {0, 0.3, 0}, {1, 0.3, 0}, 11);
  unchanged(beside, 0.3);
  unchanged(arcGraph(1.0, 0, 340), 0.3);
  // The same far pieces at a larger scale are joined: the reach is the scale's.
  std::vector<double> radius(far.nodes.size(), 0.1);
  EXPECT_EQ(joinFacingPieces(far, radius, 0.4, 0.1), 1);
  EXPECT_EQ(components(far), 1);
}

TEST(DropDoubledTips, AnEndAtACornerStays)
{
  // 0.05 from the corner, within the radius 0.1, but the left side meets the bottom at a
  // right angle: a corner, which this rule leaves alone.
  Graph g = cellWithAnOpenCorner(0.05);
  const Graph before = g;
  EXPECT_EQ(dropDoubledTips(g, uniformScales(g), kLoopFactor), 0);
  EXPECT_EQ(g.edges, before.edges);
}

TEST(DropDoubledTips, AnEndAtATStays)
{
  // A T whose stem stops 0.05 short of the bar's middle node.
  Graph g;
  addChain(g, {-1, 0, 0}, {1, 0, 0}, 21);
  addChain(g, {0, -1, 0}, {0, -0.05, 0}, 11);
  const Graph before = g;
  EXPECT_EQ(dropDoubledTips(g, uniformScales(g), kLoopFactor), 0);
  EXPECT_EQ(g.edges, before.edges);
}

TEST(DropDoubledTips, NotAnEndHookedBackOntoItsOwnBranch)
{
  // A hook: the end (0.2, 0.08) lies 0.08 from node 2 of its own branch, 0.3 back along it.
  Graph g;
  for (const auto& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.2, 0, 0),
                        Eigen::Vector3d(0.3, 0, 0), Eigen::Vector3d(0.3, 0.1, 0), Eigen::Vector3d(0.2, 0.08, 0)})
    g.nodes.push_back(p);
  for (int i = 0; i + 1 < 6; ++i)
    g.edges.push_back({i, i + 1});
  const Graph before = g;
  EXPECT_EQ(dropDoubledTips(g, uniformScales(g), kLoopFactor), 0);
  EXPECT_EQ(g.edges, before.edges);
}

TEST(DropDoubledTips, NotTheNodesOfTheEndsOwnBranch)
{
  // A Y traced densely: nodes every 0.02, a fifth of the radius, so each end has a dozen
  // nodes of its own branch within the radius, and its junction is 1.4 away.
  Graph g;
  addChain(g, {0, 0, 0}, {0, -1, 0}, 51);
  const int left = addChain(g, {-0.02, 0.02, 0}, {-1, 1, 0}, 50);
  const int right = addChain(g, {0.02, 0.02, 0}, {1, 1, 0}, 50);
  g.edges.push_back({0, left});
  g.edges.push_back({0, right});
  const Graph before = g;
  EXPECT_EQ(dropDoubledTips(g, uniformScales(g), kLoopFactor), 0);
  EXPECT_EQ(g.edges, before.edges);
}

TEST(DropDoubledTips, ASecondTraceFromTheJunctionGoes)
{
  // A second trace of the trunk from the junction, its end (0.01, -0.28) 0.022 from the
  // trunk's node at (0, -0.3): the two traces and the trunk make a cycle 0.6 long, a knot
  // (under 0.9).
  Graph g;
  addY(g);
  const int spur = addBranch(g, 0, {{0.03, -0.1, 0}, {0.03, -0.2, 0}, {0.01, -0.28, 0}});
  ASSERT_EQ(nodeDegrees(g)[0], 4);
  EXPECT_EQ(dropDoubledTips(g, uniformScales(g), kLoopFactor), 1);
  const auto degree = nodeDegrees(g);
  EXPECT_EQ(degree[0], 3);
  for (int v = spur; v < spur + 3; ++v)
    EXPECT_EQ(degree[static_cast<std::size_t>(v)], 0) << v;
  // The trunk and the arms are untouched.
  EXPECT_EQ(degree[3], 2);
  EXPECT_EQ(degree[10], 1);
}

TEST(DropDoubledTips, ABranchHuggingAnotherTubeAllTheWayGoesHoweverLongTheWayRound)
{
  // A branch leaves the left arm at K = (-0.5, 0.5) and comes down beside the trunk, within
  // 0.1 of its nodes all the way, its end 0.042 from the trunk's node at (0, -0.5). The way
  // round (K, the junction, down the trunk) is 1.2, longer than a knot's 0.9.
  Graph g;
  const int k = addY(g) + 4;
  const int spur =
      addBranch(g, k, {{-0.3, 0.2, 0}, {-0.1, -0.1, 0}, {0.02, -0.3, 0}, {0.03, -0.47, 0}});
  EXPECT_EQ(dropDoubledTips(g, uniformScales(g), kLoopFactor), 1);
  const auto degree = nodeDegrees(g);
  for (int v = spur; v < spur + 4; ++v)
    EXPECT_EQ(degree[static_cast<std::size_t>(v)], 0) << v;
  EXPECT_EQ(degree[static_cast<std::size_t>(k)], 2);
  EXPECT_EQ(independentLoops(g), 0);
}

TEST(DropDoubledTips, OnlyTheStretchThatHugsAnotherTubeGoes)
{
  // A branch from the left arm swings out and comes back to run down beside the trunk for
  // its last 0.4 (nodes 0.02-0.05 from the trunk's): that stretch goes, and the node before
  // it, 0.3 from the trunk, is the branch's end.
  Graph g;
  const int k = addY(g) + 4;
  addChain(g, {0, -1.1, 0}, {0, -2, 0}, 10);
  g.edges.push_back({10, static_cast<int>(g.nodes.size()) - 10}); // the trunk goes on to -2
  const int branch = addBranch(g, k,
                               {{-0.8, 0.0, 0}, {-0.6, -0.5, 0}, {-0.3, -0.8, 0}, {-0.05, -1.0, 0},
                                {-0.03, -1.1, 0}, {-0.03, -1.2, 0}, {-0.02, -1.3, 0}, {-0.02, -1.4, 0}});
  EXPECT_EQ(dropDoubledTips(g, uniformScales(g), kLoopFactor), 1);
  const auto degree = nodeDegrees(g);
  EXPECT_EQ(degree[static_cast<std::size_t>(branch + 2)], 1); // (-0.3, -0.8), the new end
  for (int v = branch + 3; v < branch + 8; ++v)
    EXPECT_EQ(degree[static_cast<std::size_t>(v)], 0) << v;
  EXPECT_EQ(degree[static_cast<std::size_t>(k)], 3);
}

} // namespace
