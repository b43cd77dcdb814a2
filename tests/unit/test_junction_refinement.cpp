/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * refineJunctions and extendTips on graphs laid by hand inside tubes of points:
 * - a junction moves to the point nearest to its branches' lines, held towards its old
 *   place exactly as the closed form says, and the rounded part of each branch becomes one
 *   edge;
 * - branches that leave side by side (legs at a pelvis) leave it square to their lines,
 *   through an elbow at the foot of the junction on each line; at a T and at a Y no elbow
 *   is made;
 * - a tip is extended to where the data of its tube ends, less a radius, but not across a
 *   gap to an outlier, and not at all where the data stop at the tip.
 */
#include <pcl_l1skeleton/common/grid_search.h>
#include <pcl_l1skeleton/graph/inside_test.h>
#include <pcl_l1skeleton/graph/junction_refinement.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using pcl::l1skeleton::extendTips;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::GridSearch;
using pcl::l1skeleton::InsideTest;
using pcl::l1skeleton::NodeScales;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::refineJunctions;
using unit::addChain;
using unit::hasEdge;
using unit::kPi;

// Rings of points round the segment a-b, `per_ring` points each, one every `step` along it.
void
addRings(Points& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, double step, int per_ring)
{
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  const int rings = static_cast<int>(std::round((b - a).norm() / step));
  for (int k = 0; k <= rings; ++k)
    for (int i = 0; i < per_ring; ++i) {
      const double phi = 2.0 * kPi * (i + 0.5 * (k % 2)) / per_ring;
      q.push_back(a + (static_cast<double>(k) / rings) * (b - a) +
                  radius * (std::cos(phi) * u + std::sin(phi) * v));
    }
}

NodeScales
uniformScales(const Graph& g, double radius, double h)
{
  NodeScales s;
  s.radius.assign(g.nodes.size(), radius);
  s.h.assign(g.nodes.size(), h);
  return s;
}

// The first node of the chain from `first` on whose arc length from the node `from` (through
// first) is h/2 or more: where refineJunctions's straight edge from a junction lands.
int
firstBeyond(const Graph& g, int from, int first, double half_h)
{
  double arc = (g.nodes[static_cast<std::size_t>(first)] - g.nodes[static_cast<std::size_t>(from)]).norm();
  int v = first;
  while (arc < half_h) {
    arc += (g.nodes[static_cast<std::size_t>(v + 1)] - g.nodes[static_cast<std::size_t>(v)]).norm();
    ++v;
  }
  return v;
}

// Three branches in the xy plane at 120 degrees from the origin, tubes of radius 0.2 and
// length 3; nodes on their axes every 0.15 from 0.15 on, and the junction node off centre.
struct Tripod
{
  Points q;
  Graph g;
  std::vector<int> first; // first node of each branch
};

Tripod
tripod(const Eigen::Vector3d& junction)
{
  Tripod t;
  t.g.nodes.push_back(junction);
  for (int b = 0; b < 3; ++b) {
    const double a = 2.0 * kPi * b / 3.0;
    const Eigen::Vector3d d(std::cos(a), std::sin(a), 0.0);
    addRings(t.q, Eigen::Vector3d::Zero(), 3.0 * d, 0.2, 0.02, 24);
    t.first.push_back(addChain(t.g, 0.15 * d, 3.0 * d, 20));
    t.g.edges.push_back({0, t.first.back()});
  }
  return t;
}

TEST(RefineJunctions, AJunctionMovesToItsBranchesLinesHeldTowardsItsOldPlace)
{
  const Eigen::Vector3d old(0.08, 0.05, 0.0);
  Tripod t = tripod(old);
  const GridSearch search(t.q, 0.1);
  const InsideTest inside(search);
  const double h = 0.6;
  std::vector<int> keep;
  for (const int f : t.first)
    keep.push_back(firstBeyond(t.g, 0, f, 0.5 * h));
  ASSERT_EQ(refineJunctions(t.g, uniformScales(t.g, 0.2, h), inside), 1);
  // Sum of the lines' projections diag(1.5, 1.5, 3) plus the hold 0.05 * 3 on the old
  // place: the junction lands at 0.15 / 1.65 of its old offset in the plane.
  EXPECT_NEAR((t.g.nodes[0] - (0.15 / 1.65) * old).norm(), 0.0, 1e-9);
  // The rounded part (closer than h/2 = 0.3 along the branch) is one edge now: its nodes
  // are cut off, the first node beyond it is linked to the junction.
  for (std::size_t b = 0; b < 3; ++b) {
    const int f = t.first[b];
    ASSERT_GT(keep[b], f);
    EXPECT_FALSE(hasEdge(t.g, 0, f));
    EXPECT_FALSE(hasEdge(t.g, keep[b] - 1, keep[b]));
    EXPECT_TRUE(hasEdge(t.g, 0, keep[b]));
    EXPECT_EQ(pcl::l1skeleton::nodeDegrees(t.g)[static_cast<std::size_t>(f)], 0);
  }
  // No elbow at a Y: every other node is where it was.
  const Tripod fresh = tripod(old);
  for (std::size_t v = 1; v < t.g.nodes.size(); ++v)
    EXPECT_EQ(t.g.nodes[v], fresh.g.nodes[v]);
}

// A torso up the z axis and two legs down the lines x = +-0.4, joined by a pelvis along x.
// The legs' traces run in diagonally from the junction at the origin, as contraction rounds
// them off: nodes at (+-0.1, 0, -0.1) and (+-0.2, 0, -0.2), then on the leg's line from
// z = -0.35 down.
struct Figure
{
  Points q;
  Graph g;
  int leg[2]; // first node of each leg (the diagonal part)
};

Figure
figure(double hip = 0.4)
{
  Figure f;
  addRings(f.q, {0, 0, 0}, {0, 0, 2.5}, 0.3, 0.02, 24);
  addRings(f.q, {-0.4, 0, 0}, {0.4, 0, 0}, 0.3, 0.02, 24);
  f.g.nodes.push_back(Eigen::Vector3d::Zero());
  const int torso = addChain(f.g, {0, 0, 0.15}, {0, 0, 2.4}, 16);
  f.g.edges.push_back({0, torso});
  for (int s = 0; s < 2; ++s) {
    const double x = s == 0 ? hip : -hip;
    addRings(f.q, {x, 0, 0}, {x, 0, -2.5}, 0.2, 0.02, 24);
    f.leg[s] = addChain(f.g, {0.25 * x, 0, -0.1}, {0.5 * x, 0, -0.2}, 2);
    const int line = addChain(f.g, {x, 0, -0.35}, {x, 0, -2.15}, 13);
    f.g.edges.push_back({0, f.leg[s]});
    f.g.edges.push_back({f.leg[s] + 1, line});
  }
  return f;
}

TEST(RefineJunctions, LegsLeaveThePelvisSquareToTheirLines)
{
  Figure f = figure();
  const GridSearch search(f.q, 0.1);
  const InsideTest inside(search);
  ASSERT_EQ(refineJunctions(f.g, uniformScales(f.g, 0.2, 0.6), inside), 1);
  // All three lines are vertical and centred on x = 0 together: the junction stays.
  EXPECT_NEAR(f.g.nodes[0].norm(), 0.0, 1e-12);
  for (int s = 0; s < 2; ++s) {
    const double x = s == 0 ? 0.4 : -0.4;
    const int cut = f.leg[s], elbow = f.leg[s] + 1, keep = f.leg[s] + 2;
    // The last node of the rounded part is the elbow, at the junction's foot on the leg.
    EXPECT_NEAR((f.g.nodes[static_cast<std::size_t>(elbow)] - Eigen::Vector3d(x, 0, 0)).norm(), 0.0, 1e-12);
    EXPECT_TRUE(hasEdge(f.g, 0, elbow));
    EXPECT_TRUE(hasEdge(f.g, elbow, keep));
    EXPECT_FALSE(hasEdge(f.g, 0, keep));
    EXPECT_FALSE(hasEdge(f.g, 0, cut));
    EXPECT_FALSE(hasEdge(f.g, cut, elbow));
  }
}

TEST(RefineJunctions, NoElbowForLegsWithinARadiusOfTheJunction)
{
  // Hips at x = +-0.15 with legs of radius 0.2: a straight edge from the junction stays in
  // each leg's tube.
  Figure f = figure(0.15);
  const Figure before = f;
  const GridSearch search(f.q, 0.1);
  const InsideTest inside(search);
  ASSERT_EQ(refineJunctions(f.g, uniformScales(f.g, 0.2, 0.6), inside), 1);
  for (std::size_t v = 1; v < f.g.nodes.size(); ++v)
    EXPECT_EQ(f.g.nodes[v], before.g.nodes[v]);
  for (int s = 0; s < 2; ++s)
    EXPECT_TRUE(hasEdge(f.g, 0, f.leg[s] + 2));
}

TEST(RefineJunctions, AnElbowDoesNotMakeARejectedJunctionAcceptable)
{
  // Thin tubes (radius 0.1), legs 0.8 to either side, and traces that run in diagonally
  // all the way to (+-0.8, 0, -0.8): the straight edge from the junction to the first node
  // beyond the rounded part (h = 2) crosses the empty crotch, 0.3 from every surface. The
  // elbows through the hips would stay inside, but the junction is left as it was.
  Points q;
  addRings(q, {0, 0, 0}, {0, 0, 2.5}, 0.1, 0.02, 24);
  addRings(q, {-0.8, 0, 0}, {0.8, 0, 0}, 0.1, 0.02, 24);
  Graph g;
  g.nodes.push_back(Eigen::Vector3d::Zero());
  g.edges.push_back({0, addChain(g, {0, 0, 0.15}, {0, 0, 2.4}, 16)});
  for (const double x : {0.8, -0.8}) {
    addRings(q, {x, 0, 0}, {x, 0, -5.0}, 0.1, 0.02, 24);
    const int diagonal = addChain(g, {0.25 * x, 0, -0.2}, {0.75 * x, 0, -0.6}, 3);
    const int line = addChain(g, {x, 0, -0.8}, {x, 0, -4.8}, 21);
    g.edges.push_back({0, diagonal});
    g.edges.push_back({diagonal + 2, line});
  }
  const Graph before = g;
  const GridSearch search(q, 0.1);
  const InsideTest inside(search);
  ASSERT_FALSE(inside.segmentInside(Eigen::Vector3d::Zero(), 0.1, {0.8, 0, -0.8}, 0.1));
  ASSERT_TRUE(inside.segmentInside(Eigen::Vector3d::Zero(), 0.1, {0.8, 0, 0}, 0.1));
  ASSERT_TRUE(inside.segmentInside({0.8, 0, 0}, 0.1, {0.8, 0, -0.8}, 0.1));
  EXPECT_EQ(refineJunctions(g, uniformScales(g, 0.1, 2.0), inside), 0);
  EXPECT_EQ(g.nodes, before.nodes);
  EXPECT_EQ(g.edges.size(), before.edges.size());
}

TEST(RefineJunctions, NoElbowAtAT)
{
  // A rod along x with a rung up y from its middle; the junction a little off the rod.
  Points q;
  addRings(q, {-3, 0, 0}, {3, 0, 0}, 0.2, 0.02, 24);
  addRings(q, {0, 0, 0}, {0, 3, 0}, 0.2, 0.02, 24);
  Graph g;
  g.nodes.push_back({0.0, 0.06, 0.0});
  const int left = addChain(g, {-0.15, 0, 0}, {-3, 0, 0}, 20);
  const int right = addChain(g, {0.15, 0, 0}, {3, 0, 0}, 20);
  const int up = addChain(g, {0, 0.15, 0}, {0, 3, 0}, 20);
  g.edges.push_back({0, left});
  g.edges.push_back({0, right});
  g.edges.push_back({0, up});
  const Graph before = g;
  std::vector<int> keep;
  for (const int f : {left, right, up})
    keep.push_back(firstBeyond(g, 0, f, 0.3));
  const GridSearch search(q, 0.1);
  const InsideTest inside(search);
  ASSERT_EQ(refineJunctions(g, uniformScales(g, 0.2, 0.6), inside), 1);
  // On the rod's line; across it held by 0.15 against the rung's 1: y = 0.15 * 0.06 / 2.15.
  EXPECT_NEAR((g.nodes[0] - Eigen::Vector3d(0, 0.15 * 0.06 / 2.15, 0)).norm(), 0.0, 1e-9);
  for (std::size_t v = 1; v < g.nodes.size(); ++v)
    EXPECT_EQ(g.nodes[v], before.nodes[v]);
  for (const int k : keep)
    EXPECT_TRUE(hasEdge(g, 0, k));
}

TEST(RefineJunctions, NoElbowWhereTheLinesCrossWide)
{
  // A Y whose branch along +x runs 0.6 beside the point where the other two meet, in a
  // thick tube that holds the corner an elbow would make: at 120 degrees from the others,
  // its offset is a bend, and the branch keeps a straight edge to the junction. The
  // junction lands at y = 0.6 / 1.65, 0.24 off that branch's line (more than a radius),
  // and the branch's first node lies in the rounded part.
  Points q;
  addRings(q, {-0.7, 0.6, 0}, {3, 0.6, 0}, 0.75, 0.02, 24);
  Graph g;
  g.nodes.push_back(Eigen::Vector3d::Zero());
  std::vector<int> first;
  first.push_back(static_cast<int>(g.nodes.size()));
  g.nodes.push_back({0.1, 0.2, 0});
  g.edges.push_back({first[0], addChain(g, {0.3, 0.6, 0}, {3, 0.6, 0}, 20)});
  for (int b = 1; b < 3; ++b) {
    const double a = 2.0 * kPi * b / 3.0;
    const Eigen::Vector3d d(std::cos(a), std::sin(a), 0.0);
    addRings(q, Eigen::Vector3d::Zero(), 3.0 * d, 0.2, 0.02, 24);
    first.push_back(addChain(g, 0.15 * d, 3.0 * d, 20));
  }
  for (const int f : first)
    g.edges.push_back({0, f});
  const Graph before = g;
  const GridSearch search(q, 0.1);
  const InsideTest inside(search);
  ASSERT_EQ(refineJunctions(g, uniformScales(g, 0.2, 0.6), inside), 1);
  EXPECT_NEAR((g.nodes[0] - Eigen::Vector3d(0, 0.6 / 1.65, 0)).norm(), 0.0, 1e-9);
  for (std::size_t v = 1; v < g.nodes.size(); ++v)
    EXPECT_EQ(g.nodes[v], before.nodes[v]);
  EXPECT_TRUE(hasEdge(g, 0, first[0] + 1));
}

// A branch along x, nodes every 0.1 from 0 to 1 (the tip), in a tube of rings of radius 0.1
// one every 0.01 from x = 0 to x = reach.
struct Rod
{
  Points q;
  Graph g;
};

Rod
rod(double reach)
{
  Rod r;
  addRings(r.q, {0, 0, 0}, {reach, 0, 0}, 0.1, 0.01, 12);
  addChain(r.g, {0, 0, 0}, {1, 0, 0}, 11);
  return r;
}

TEST(ExtendTips, ATipGoesToWhereItsTubesDataEndLessARadius)
{
  Rod r = rod(1.5);
  const GridSearch search(r.q, 0.05);
  EXPECT_EQ(extendTips(r.g, uniformScales(r.g, 0.1, 0.8), r.q, search), 1);
  EXPECT_NEAR((r.g.nodes[10] - Eigen::Vector3d(1.4, 0, 0)).norm(), 0.0, 1e-9);
  // The other end has data only behind it (t < 0 from there): it stays.
  EXPECT_EQ(r.g.nodes[0], Eigen::Vector3d::Zero());
}

TEST(ExtendTips, NotAcrossAGapToAnOutlier)
{
  Rod r = rod(1.5);
  r.q.push_back({1.8, 0, 0}); // 0.3 beyond the data: more than a quarter radius
  r.q.push_back({1.6, 0.05, 0});
  const GridSearch search(r.q, 0.05);
  extendTips(r.g, uniformScales(r.g, 0.1, 0.8), r.q, search);
  EXPECT_NEAR((r.g.nodes[10] - Eigen::Vector3d(1.4, 0, 0)).norm(), 0.0, 1e-9);
}

TEST(ExtendTips, NotWhereTheDataStopWithinARadius)
{
  Rod r = rod(1.05);
  const GridSearch search(r.q, 0.05);
  EXPECT_EQ(extendTips(r.g, uniformScales(r.g, 0.1, 0.8), r.q, search), 0);
  EXPECT_EQ(r.g.nodes[10], Eigen::Vector3d(1, 0, 0));
}

} // namespace
