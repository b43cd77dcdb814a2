/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * trackTube and joinEndsAlongTubes on graphs laid by hand inside scanned tubes, against the
 * tubes' exact axes: a ring whose far side is scanned ten times thinner is closed along its
 * axis, where no straight join reaches; a stem short of its bar is joined to the bar; and
 * no walk crosses a stretch without points, runs past the cap of its tube, or jumps into a
 * tube alongside.
 */
#include <pcl_l1skeleton/common/grid_search.h>
#include <pcl_l1skeleton/graph/facing_ends.h>
#include <pcl_l1skeleton/graph/inside_test.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/tube_tracking.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{
using pcl::l1skeleton::adjacency;
using pcl::l1skeleton::connectedComponents;
using pcl::l1skeleton::GridSearch;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::independentLoops;
using pcl::l1skeleton::InsideTest;
using pcl::l1skeleton::joinEndsAlongTubes;
using pcl::l1skeleton::joinEndsToBranches;
using pcl::l1skeleton::joinFacingEnds;
using pcl::l1skeleton::nodeDegrees;
using pcl::l1skeleton::NodeScales;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::trackTube;
using pcl::l1skeleton::TubeTrack;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTube = 0.1;
// h = 0.4 at every node: straight joins reach 0.8, walks 1.6, and with the skeletonizer's
// loop factor of 6 a cycle shorter than 1.2 is a knot.
constexpr double kH = 0.4;
constexpr double kLoopFactor = 6.0;
// The smallest scale of a section fit (the skeletonizer passes h0 / 2).
constexpr double kMinScale = 0.1;

// The ring: axis the unit circle in the xy plane.
Eigen::Vector3d
ringAxis(double angle)
{
  return {std::cos(angle), std::sin(angle), 0.0};
}

// Points on a ring tube of radius kTube between two angles, `per_unit` per unit of axis length.
void
addRingSurface(Points& q, double from, double to, double per_unit, unit::Random& rng)
{
  const int count = static_cast<int>(per_unit * (to - from));
  for (int i = 0; i < count; ++i) {
    const double t = from + (to - from) * rng.uniform(), phi = 2.0 * kPi * rng.uniform();
    const Eigen::Vector3d radial = ringAxis(t);
    q.push_back(radial + kTube * (std::cos(phi) * radial + std::sin(phi) * Eigen::Vector3d::UnitZ()));
  }
}

// The ring's skeleton over [from, to] (angles), one chain with a node every 0.1 radians.
Graph
ringArc(double from, double to)
{
  Graph g;
  const int steps = static_cast<int>(std::lround((to - from) / 0.1));
  for (int k = 0; k <= steps; ++k) {
    g.nodes.push_back(ringAxis(from + (to - from) * k / steps));
    if (k > 0)
      g.edges.push_back({k - 1, k});
  }
  return g;
}

// The gap of the ring's skeleton: a quarter of the ring, from -pi/4 to pi/4 (through angle
// 0). Its ends are sqrt(2) apart and the chord between them passes 0.29 from the axis, three
// tube radii: no straight join reaches across or stays in the tube.
constexpr double kGapFrom = -kPi / 4.0, kGapTo = kPi / 4.0;

Graph
ringOpenAtAQuarter()
{
  return ringArc(kGapTo, 2.0 * kPi + kGapFrom);
}

TEST(TrackTube, FollowsAThinlyScannedArcAlongItsAxis)
{
  unit::Random rng(5);
  Points q;
  addRingSurface(q, kGapTo, 2.0 * kPi + kGapFrom, 2000.0, rng);
  addRingSurface(q, kGapFrom, kGapTo, 200.0, rng); // ten times thinner
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  const Graph g = ringOpenAtAQuarter();
  const NodeScales scales = unit::uniformScales(g, kTube, kH);
  const auto adj = adjacency(g);
  const int first = 0, last = static_cast<int>(g.nodes.size()) - 1;
  const TubeTrack t = trackTube(g, adj, scales, last, q, search, inside, kMinScale, kLoopFactor);
  EXPECT_EQ(t.reached, first);
  ASSERT_GE(t.centres.size(), 5u);
  // Every centre on the axis: within a fifth of a radius of the unit circle, in its plane.
  for (const Eigen::Vector3d& c : t.centres) {
    EXPECT_NEAR(std::hypot(c.x(), c.y()), 1.0, 0.2 * kTube);
    EXPECT_NEAR(c.z(), 0.0, 0.2 * kTube);
    EXPECT_GT(c.x(), std::cos(kGapTo) - kTube); // inside the gap's stretch of the ring
  }
  // The walk's length is the arc's, not the chord's.
  EXPECT_NEAR(t.length, kGapTo - kGapFrom, 0.15);
}

TEST(JoinEndsAlongTubes, ClosesARingWhereStraightJoinsCannot)
{
  unit::Random rng(5);
  Points q;
  addRingSurface(q, kGapTo, 2.0 * kPi + kGapFrom, 2000.0, rng);
  addRingSurface(q, kGapFrom, kGapTo, 200.0, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = ringOpenAtAQuarter();
  NodeScales scales = unit::uniformScales(g, kTube, kH);
  const std::size_t before = g.nodes.size();
  // The straight joins leave the gap: too far for the facing ends, and the chord leaves the
  // tube for the join into a branch.
  Graph straight = g;
  EXPECT_EQ(joinFacingEnds(straight, scales, kLoopFactor), 0);
  EXPECT_EQ(joinEndsToBranches(straight, scales, inside, kLoopFactor), 0);
  EXPECT_EQ(joinEndsAlongTubes(g, scales, q, search, inside, kMinScale, kLoopFactor), 1);
  EXPECT_EQ(independentLoops(g), 1);
  for (const int d : nodeDegrees(g))
    EXPECT_EQ(d, 2);
  // The new nodes lie on the axis, and have their scales.
  ASSERT_GT(g.nodes.size(), before);
  ASSERT_EQ(scales.radius.size(), g.nodes.size());
  ASSERT_EQ(scales.h.size(), g.nodes.size());
  for (std::size_t v = before; v < g.nodes.size(); ++v) {
    EXPECT_NEAR(g.nodes[v].head<2>().norm(), 1.0, 0.2 * kTube);
    EXPECT_DOUBLE_EQ(scales.h[v], kH);
    EXPECT_GT(scales.radius[v], 0.0);
  }
}

TEST(JoinEndsAlongTubes, TheHookOfTheEndAWalkPassesByIsCut)
{
  // The ring's gap as above, but the end at the gap's far side is hooked onto the tube's
  // inner wall (1.2 radii off the axis), as the contraction leaves a thinly scanned end. The
  // walk along the axis reaches the node behind the hook; the hook would be left a spur.
  unit::Random rng(5);
  Points q;
  addRingSurface(q, kGapTo, 2.0 * kPi + kGapFrom, 2000.0, rng);
  addRingSurface(q, kGapFrom, kGapTo, 200.0, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = ringOpenAtAQuarter();
  g.nodes[0] = (1.0 - 1.2 * kTube) * ringAxis(kGapTo - 0.05);
  NodeScales scales = unit::uniformScales(g, kTube, kH);
  EXPECT_EQ(joinEndsAlongTubes(g, scales, q, search, inside, kMinScale, kLoopFactor), 1);
  EXPECT_EQ(independentLoops(g), 1);
  const std::vector<int> degree = nodeDegrees(g);
  EXPECT_EQ(degree[0], 0); // the hook, cut
  for (std::size_t v = 1; v < degree.size(); ++v)
    EXPECT_EQ(degree[v], 2) << "node " << v;
}

TEST(JoinEndsAlongTubes, NotAcrossAStretchWithoutPoints)
{
  unit::Random rng(5);
  Points q;
  addRingSurface(q, kGapTo, 2.0 * kPi + kGapFrom, 2000.0, rng);
  // Only the first and last tenth of the gap are scanned: its middle has no points.
  addRingSurface(q, kGapFrom, kGapFrom + 0.15, 2000.0, rng);
  addRingSurface(q, kGapTo - 0.15, kGapTo, 2000.0, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = ringOpenAtAQuarter();
  NodeScales scales = unit::uniformScales(g, kTube, kH);
  const auto adj = adjacency(g);
  const TubeTrack t = trackTube(g, adj, scales, 0, q, search, inside, kMinScale, kLoopFactor);
  EXPECT_EQ(t.reached, -1);
  for (const Eigen::Vector3d& c : t.centres)
    EXPECT_GT(std::atan2(c.y(), c.x()), kGapTo - 0.15 - kTube); // no centre past the points
  EXPECT_EQ(joinEndsAlongTubes(g, scales, q, search, inside, kMinScale, kLoopFactor), 0);
  EXPECT_EQ(independentLoops(g), 0);
}

// A straight chain along the x axis from `from` to `to`, a node every 0.1, at height y.
Graph
straightChain(double from, double to, double y)
{
  Graph g;
  const int steps = static_cast<int>(std::lround((to - from) / 0.1));
  for (int k = 0; k <= steps; ++k) {
    g.nodes.push_back({from + (to - from) * k / steps, y, 0.0});
    if (k > 0)
      g.edges.push_back({k - 1, k});
  }
  return g;
}

// Append b's nodes and edges to a.
void
append(Graph& a, const Graph& b)
{
  const int offset = static_cast<int>(a.nodes.size());
  a.nodes.insert(a.nodes.end(), b.nodes.begin(), b.nodes.end());
  for (const auto& e : b.edges)
    a.edges.push_back({e[0] + offset, e[1] + offset});
}

// Two straight chains along x (the first from x0 to x1 at y0, the second from x2 to x3 at
// y2), uniform scales, and the walk from the first chain's last node.
struct TwoChainWalk
{
  Graph g;
  int end = -1; //!< the first chain's last node, where the walk starts
  NodeScales scales;
  TubeTrack track;
};

TwoChainWalk
walkFromFirstChain(const Points& q,
                   const pcl::l1skeleton::NeighborSearch& search,
                   const InsideTest& inside,
                   double x0, double x1, double y0, double x2, double x3, double y2)
{
  TwoChainWalk w;
  w.g = straightChain(x0, x1, y0);
  w.end = static_cast<int>(w.g.nodes.size()) - 1;
  append(w.g, straightChain(x2, x3, y2));
  w.scales = unit::uniformScales(w.g, kTube, kH);
  w.track = trackTube(w.g, adjacency(w.g), w.scales, w.end, q, search, inside, kMinScale, kLoopFactor);
  return w;
}

TEST(JoinEndsAlongTubes, AStemShortOfItsBarJoinsTheBar)
{
  // A T: the bar along x at y = 0, the stem along y from the bar up to y = 1.5; the stem's
  // skeleton stops 0.6 short of the bar.
  unit::Random rng(7);
  Points q;
  unit::addTubeSurface(q, {-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, kTube, 4000, rng);
  unit::addTubeSurface(q, {0.0, kTube, 0.0}, {0.0, 1.5, 0.0}, kTube, 3000, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = straightChain(-1.0, 1.0, 0.0);
  Graph stem;
  for (int k = 0; k <= 9; ++k) {
    stem.nodes.push_back({0.0, 0.6 + 0.1 * k, 0.0});
    if (k > 0)
      stem.edges.push_back({k - 1, k});
  }
  const int stem_end = static_cast<int>(g.nodes.size());
  append(g, stem);
  NodeScales scales = unit::uniformScales(g, kTube, kH);
  std::vector<int> component;
  ASSERT_EQ(connectedComponents(g, component), 2);
  const auto adj = adjacency(g);
  const TubeTrack t = trackTube(g, adj, scales, stem_end, q, search, inside, kMinScale, kLoopFactor);
  ASSERT_GE(t.reached, 0);
  EXPECT_LT(t.reached, stem_end); // a node of the bar
  EXPECT_NEAR(g.nodes[static_cast<std::size_t>(t.reached)].x(), 0.0, 0.15);
  for (const Eigen::Vector3d& c : t.centres)
    EXPECT_NEAR(c.x(), 0.0, 0.2 * kTube);
  EXPECT_EQ(joinEndsAlongTubes(g, scales, q, search, inside, kMinScale, kLoopFactor), 1);
  EXPECT_EQ(connectedComponents(g, component), 1);
}

TEST(JoinEndsAlongTubes, WithinOnePieceOnlyAGapBetweenEndsIsClosed)
{
  // The T of the test above, with the stem's top tied to the bar's right end by a third tube:
  // one piece. The stem's walk reaches the side of the bar, which in one piece may as well be
  // a limb resting on another (a leaf on the leaf below) as a hole, so it is not joined; the
  // straight joins (joinEndsToBranches) take such a T where the segment stays in the shape.
  unit::Random rng(7);
  Points q;
  unit::addTubeSurface(q, {-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, kTube, 4000, rng);
  unit::addTubeSurface(q, {0.0, kTube, 0.0}, {0.0, 1.5, 0.0}, kTube, 3000, rng);
  unit::addTubeSurface(q, {0.0, 1.5, 0.0}, {1.0, 0.0, 0.0}, kTube, 3600, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g = straightChain(-1.0, 1.0, 0.0); // nodes 0..20, node 20 at (1, 0)
  const int bar_end = static_cast<int>(g.nodes.size()) - 1;
  const int stem_end = static_cast<int>(g.nodes.size());
  for (int k = 0; k <= 9; ++k) {
    g.nodes.push_back({0.0, 0.6 + 0.1 * k, 0.0});
    if (k > 0)
      g.edges.push_back({stem_end + k - 1, stem_end + k});
  }
  const int stem_top = static_cast<int>(g.nodes.size()) - 1;
  int previous = stem_top;
  for (int k = 1; k < 18; ++k) { // the third tube, (0, 1.5) to (1, 0)
    g.nodes.push_back(Eigen::Vector3d(0.0, 1.5, 0.0) + (k / 18.0) * Eigen::Vector3d(1.0, -1.5, 0.0));
    const int v = static_cast<int>(g.nodes.size()) - 1;
    g.edges.push_back({previous, v});
    previous = v;
  }
  g.edges.push_back({previous, bar_end});
  NodeScales scales = unit::uniformScales(g, kTube, kH);
  std::vector<int> component;
  ASSERT_EQ(connectedComponents(g, component), 1);
  const auto adj = adjacency(g);
  const TubeTrack t = trackTube(g, adj, scales, stem_end, q, search, inside, kMinScale, kLoopFactor);
  ASSERT_GE(t.reached, 0);
  EXPECT_LT(t.reached, bar_end); // the side of the bar
  EXPECT_EQ(joinEndsAlongTubes(g, scales, q, search, inside, kMinScale, kLoopFactor), 0);
}

TEST(JoinEndsAlongTubes, AWalkStoppedByTheEndOfTheDataLeapsNoGap)
{
  // One straight tube along x whose scan misses 0.25 of it (from x = 1 to 1.25); the skeleton
  // is in two pieces, up to x = 0.7 and from x = 1.25. The walk from x = 0.7 stops where the
  // points stop; the next piece's first node lies ahead of it, within the few radii that a
  // walk stopped by a junction may leap, but the leap would cross the unscanned stretch.
  unit::Random rng(13);
  Points q;
  unit::addTubeSurface(q, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, kTube, 2000, rng);
  unit::addTubeSurface(q, {1.25, 0.0, 0.0}, {2.25, 0.0, 0.0}, kTube, 2000, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  const TwoChainWalk w = walkFromFirstChain(q, search, inside, 0.0, 0.7, 0.0, 1.25, 2.25, 0.0);
  const TubeTrack& t = w.track;
  EXPECT_EQ(t.reached, -1);
  ASSERT_FALSE(t.centres.empty());
  EXPECT_GT(t.centres.back().x(), 0.85); // it followed the tube to where the points end
  EXPECT_LE(t.centres.back().x(), 1.0 + 0.5 * kTube);
  // The leap it did not make: the next piece's first node is ahead within 3 radii.
  EXPECT_LE((w.g.nodes[static_cast<std::size_t>(w.end + 1)] - t.centres.back()).norm(), 3.0 * kTube + 1e-9);
}

TEST(JoinEndsAlongTubes, TwoWalksIntoOneCornerMeetThere)
{
  // The square of tubes with corners (0,0), (2,0), (2,2), (0,2), its skeleton one path from
  // (1.6,0) round to (2,0.4): both sides stop 0.4 short of the corner (2,0), where no node is
  // for either walk to reach. Each walk stops where its sections start to cut the other
  // side's tube; their lines meet at the corner.
  unit::Random rng(11);
  Points q;
  const std::vector<Eigen::Vector3d> corners = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  for (std::size_t c = 0; c < 4; ++c)
    unit::addTubeSurface(q, corners[c], corners[(c + 1) % 4], kTube, 4000, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g;
  const std::vector<Eigen::Vector3d> path = {{1.6, 0, 0}, {0, 0, 0}, {0, 2, 0}, {2, 2, 0}, {2, 0.4, 0}};
  g.nodes.push_back(path.front());
  for (std::size_t c = 1; c < path.size(); ++c) {
    const int steps = static_cast<int>(std::lround((path[c] - path[c - 1]).norm() / 0.1));
    for (int k = 1; k <= steps; ++k) {
      g.nodes.push_back(path[c - 1] + (path[c] - path[c - 1]) * (static_cast<double>(k) / steps));
      const int n = static_cast<int>(g.nodes.size());
      g.edges.push_back({n - 2, n - 1});
    }
  }
  NodeScales scales = unit::uniformScales(g, kTube, kH);
  const auto adj = adjacency(g);
  const int last = static_cast<int>(g.nodes.size()) - 1;
  EXPECT_EQ(trackTube(g, adj, scales, 0, q, search, inside, kMinScale, kLoopFactor).reached, -1);
  EXPECT_EQ(trackTube(g, adj, scales, last, q, search, inside, kMinScale, kLoopFactor).reached, -1);
  const std::size_t before = g.nodes.size();
  EXPECT_EQ(joinEndsAlongTubes(g, scales, q, search, inside, kMinScale, kLoopFactor), 1);
  EXPECT_EQ(independentLoops(g), 1);
  for (const int d : nodeDegrees(g))
    EXPECT_EQ(d, 2);
  // The walks' nodes lie on the sides' axes, and one of them (or the point where their
  // lines meet) within half a radius of the corner.
  double corner = std::numeric_limits<double>::infinity();
  for (std::size_t v = before; v < g.nodes.size(); ++v) {
    const Eigen::Vector3d& x = g.nodes[v];
    EXPECT_LT(std::min(std::abs(x.y()), std::abs(x.x() - 2.0)), 0.2 * kTube);
    corner = std::min(corner, (x - Eigen::Vector3d(2, 0, 0)).norm());
  }
  EXPECT_LT(corner, 0.5 * kTube);
}

TEST(JoinEndsAlongTubes, WalksThatConvergeAtAnAcuteAngleDoNotMeet)
{
  // Two tubes from (-0.8,0) and (0.8,0) up to where they touch at (0,1.4): an inverted V of
  // 60 degrees, the skeleton of each stopping 0.4 short of the apex. Walks into an acute
  // corner cannot be told from two limbs that lean together and touch (on the 20K tree, two
  // limbs did so and a meeting closed a false loop), so they are not joined.
  unit::Random rng(17);
  Points q;
  const Eigen::Vector3d apex(0.0, 1.4, 0.0), left(-0.8, 0.0, 0.0), right(0.8, 0.0, 0.0);
  unit::addTubeSurface(q, left, apex, kTube, 3000, rng);
  unit::addTubeSurface(q, right, apex, kTube, 3000, rng);
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  Graph g;
  const auto leg = [&](const Eigen::Vector3d& from) {
    Graph chain;
    const Eigen::Vector3d to = apex + (from - apex).normalized() * 0.4;
    for (int k = 0; k <= 12; ++k) {
      chain.nodes.push_back(from + (to - from) * (k / 12.0));
      if (k > 0)
        chain.edges.push_back({k - 1, k});
    }
    return chain;
  };
  g = leg(left);
  append(g, leg(right));
  NodeScales scales = unit::uniformScales(g, kTube, kH);
  EXPECT_EQ(joinEndsAlongTubes(g, scales, q, search, inside, kMinScale, kLoopFactor), 0);
  std::vector<int> component;
  EXPECT_EQ(connectedComponents(g, component), 2);
}

TEST(JoinEndsAlongTubes, AWalkStopsAtTheCapAndNeverJumpsIntoATubeAlongside)
{
  // Two parallel tubes 0.3 apart (a radius of air between their surfaces), each
  // from x = 0 to x = 2 with a cap at x = 2. The first's skeleton stops at x = 1.2; the
  // second's runs its whole length.
  unit::Random rng(9);
  Points q;
  unit::addTubeSurface(q, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, kTube, 4000, rng);
  unit::addTubeSurface(q, {0.0, 0.3, 0.0}, {2.0, 0.3, 0.0}, kTube, 4000, rng);
  for (int i = 0; i < 200; ++i) { // the caps: discs closing the tubes at x = 2
    const double rho = kTube * std::sqrt(rng.uniform()), phi = 2.0 * kPi * rng.uniform();
    for (const double y : {0.0, 0.3})
      q.push_back({2.0, y + rho * std::cos(phi), rho * std::sin(phi)});
  }
  const GridSearch search(q, 0.05);
  const InsideTest inside(search);
  TwoChainWalk w = walkFromFirstChain(q, search, inside, 0.0, 1.2, 0.0, 0.0, 2.0, 0.3);
  const TubeTrack& t = w.track;
  EXPECT_EQ(t.reached, -1);
  ASSERT_FALSE(t.centres.empty());
  for (const Eigen::Vector3d& c : t.centres) {
    EXPECT_NEAR(c.y(), 0.0, 0.2 * kTube); // in its own tube
    EXPECT_LE(c.x(), 2.0 + 0.1 * kTube);  // not past the cap
  }
  EXPECT_GT(t.centres.back().x(), 1.6); // it did follow the tube
  EXPECT_EQ(joinEndsAlongTubes(w.g, w.scales, q, search, inside, kMinScale, kLoopFactor), 0);
  std::vector<int> component;
  EXPECT_EQ(connectedComponents(w.g, component), 2);
}

} // namespace
