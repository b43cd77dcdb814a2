/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * uncoveredClusters, isStraightTube and recoverUncoveredTubes on scanned tubes with exact
 * axes: a square frame whose skeleton runs round three sides only (a cube face whose fourth
 * edge, scanned thinly, the contraction left without samples), checked against a
 * brute-force nearest-node search; point sets of known shape; and a tube apart from the
 * frame, which the data do not join to it.
 */
#include <pcl_l1skeleton/graph/inside_test.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/surface_adjacency.h>
#include <pcl_l1skeleton/graph/uncovered_tubes.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
using pcl::l1skeleton::connectedComponents;
using pcl::l1skeleton::describeCluster;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::independentLoops;
using pcl::l1skeleton::InsideTest;
using pcl::l1skeleton::isStraightTube;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::recoverUncoveredTubes;
using pcl::l1skeleton::uncoveredClusters;
using pcl::l1skeleton::UncoveredCluster;

constexpr double kTube = 0.1;
constexpr double kSide = 2.0;
constexpr double kH0 = 0.15;
constexpr int kPointsPerSide = 2600;

// The frame's corners in the xz plane, counter-clockwise from the origin; its left side
// runs from corner 3 back to corner 0.
const Eigen::Vector3d kCorner[4] = {{0, 0, 0}, {kSide, 0, 0}, {kSide, 0, kSide}, {0, 0, kSide}};

// The four sides scanned; nodes 0.05 apart along the bottom, right and top sides only.
void
layFrame(Points& q, Graph& g, unit::Random& rng)
{
  for (int k = 0; k < 4; ++k)
    unit::addTubeSurface(q, kCorner[k], kCorner[(k + 1) % 4], kTube, kPointsPerSide, rng);
  const int nodes_per_side = static_cast<int>(std::lround(kSide / 0.05));
  for (int k = 0; k < 3; ++k)
    for (int i = (k == 0 ? 0 : 1); i <= nodes_per_side; ++i) {
      g.nodes.push_back(kCorner[k] +
                        (kCorner[k + 1] - kCorner[k]) * (static_cast<double>(i) / nodes_per_side));
      if (g.nodes.size() > 1)
        g.edges.push_back({static_cast<int>(g.nodes.size()) - 2, static_cast<int>(g.nodes.size()) - 1});
    }
}

// Nodes along the left side too, from the top side's last node (corner 3) round to the
// bottom side's first (corner 0): the frame's skeleton closed all round.
void
closeLeftSide(Graph& g)
{
  const int top_end = static_cast<int>(g.nodes.size()) - 1;
  const Eigen::Vector3d step(0, 0, 0.05);
  const int first = unit::addChain(g, kCorner[3] - step, kCorner[0] + step, 39);
  g.edges.push_back({top_end, first});
  g.edges.push_back({first + 38, 0});
}

// The skeleton's limit for its points, as the skeletonizer sets it: 2 radii plus h0 / 2.
constexpr double kLimit = 2.0 * kTube + 0.5 * kH0;

std::vector<int>
nodeOfPoint(const Graph& g, const Points& q)
{
  const std::vector<double> limit(g.nodes.size(), kLimit);
  return pcl::l1skeleton::assignPointsToNodes(q, g.nodes, limit, 2.0 * kH0, 1);
}

// Indices of the points farther than kLimit from every node, by testing every node.
std::vector<int>
bruteForceUncovered(const Graph& g, const Points& q)
{
  std::vector<int> out;
  for (std::size_t j = 0; j < q.size(); ++j) {
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& x : g.nodes)
      best = std::min(best, (q[j] - x).norm());
    if (best > kLimit)
      out.push_back(static_cast<int>(j));
  }
  return out;
}

TEST(UncoveredClusters, ThePointsOfTheSideWithoutSkeletonExactly)
{
  unit::Random rng(21);
  Points q;
  Graph g;
  layFrame(q, g, rng);
  const std::vector<UncoveredCluster> clusters = uncoveredClusters(nodeOfPoint(g, q), q, 0.5 * kH0);
  ASSERT_EQ(clusters.size(), 1u);
  const UncoveredCluster& c = clusters[0];
  EXPECT_EQ(c.points, bruteForceUncovered(g, q));
  // All of them on the left side, whose axis is x = 0 along z, away from its corners.
  for (const int j : c.points) {
    const Eigen::Vector3d& p = q[static_cast<std::size_t>(j)];
    EXPECT_NEAR(std::hypot(p.x(), p.y()), kTube, 1e-9);
  }
  EXPECT_GT(std::abs(c.axis.z()), 0.999);
  EXPECT_NEAR(c.tube_radius, kTube, 0.01);
  EXPECT_LT(c.radial_spread, 0.05);
  // The side runs from z = 0 to 2; its points within kLimit of the corner nodes are
  // covered: those within sqrt(kLimit^2 - radius^2) of a corner along the axis.
  const double covered = std::sqrt(kLimit * kLimit - kTube * kTube);
  EXPECT_NEAR(c.centroid.z() + c.t_min, covered, 0.03);
  EXPECT_NEAR(c.centroid.z() + c.t_max, kSide - covered, 0.03);
}

TEST(UncoveredClusters, NoneWhereTheSkeletonCoversEverything)
{
  unit::Random rng(22);
  Points q;
  Graph g;
  layFrame(q, g, rng);
  closeLeftSide(g);
  EXPECT_TRUE(uncoveredClusters(nodeOfPoint(g, q), q, 0.5 * kH0).empty());
  EXPECT_TRUE(bruteForceUncovered(g, q).empty());
}

std::vector<int>
allIndices(const Points& q)
{
  std::vector<int> all(q.size());
  for (std::size_t j = 0; j < q.size(); ++j)
    all[j] = static_cast<int>(j);
  return all;
}

TEST(IsStraightTube, ATubeSurfaceIsOneAndAScatterAHalfShellAStripOrAStubAreNot)
{
  unit::Random rng(23);
  Points tube;
  unit::addTubeSurface(tube, {0, 0, 0}, {1, 0, 0}, kTube, 1000, rng);
  EXPECT_TRUE(isStraightTube(describeCluster(allIndices(tube), tube), kH0));

  // Outliers strung along a line: a uniform volume of the same cylinder.
  Points scatter;
  while (scatter.size() < 1000) {
    const double x = rng.uniform(0.0, 1.0), y = rng.uniform(-kTube, kTube), z = rng.uniform(-kTube, kTube);
    const Eigen::Vector3d p(x, y, z);
    if (std::hypot(p.y(), p.z()) <= kTube)
      scatter.push_back(p);
  }
  const UncoveredCluster s = describeCluster(allIndices(scatter), scatter);
  EXPECT_GT(s.radial_spread, 0.2);
  EXPECT_FALSE(isStraightTube(s, kH0));

  // The side of a tube seen from one viewpoint: the axis of the points misses the tube's.
  Points half;
  for (const Eigen::Vector3d& p : tube)
    if (p.y() > 0.0)
      half.push_back(p);
  EXPECT_FALSE(isStraightTube(describeCluster(allIndices(half), half), kH0));

  // A flat strip as wide as the tube.
  Points strip;
  for (int i = 0; i < 1000; ++i)
    strip.push_back({rng.uniform(0.0, 1.0), rng.uniform(-kTube, kTube), 0.0});
  EXPECT_FALSE(isStraightTube(describeCluster(allIndices(strip), strip), kH0));

  // A tube shorter than 2 h0.
  Points stub;
  unit::addTubeSurface(stub, {0, 0, 0}, {1.8 * kH0, 0, 0}, 0.3 * kTube, 500, rng);
  const UncoveredCluster b = describeCluster(allIndices(stub), stub);
  EXPECT_LT(b.elongation, 0.3);
  EXPECT_FALSE(isStraightTube(b, kH0));
}

TEST(RecoverUncoveredTubes, ClosesTheFrameAlongItsSideWithoutSkeleton)
{
  unit::Random rng(24);
  Points q;
  Graph g;
  layFrame(q, g, rng);
  const int ends[2] = {0, static_cast<int>(g.nodes.size()) - 1}; // at corners 0 and 3
  const std::size_t old_nodes = g.nodes.size();
  std::vector<double> radius(g.nodes.size(), kTube);
  const unit::BruteForceSearch search(q);
  const InsideTest inside(search);
  ASSERT_EQ(independentLoops(g), 0);

  EXPECT_EQ(recoverUncoveredTubes(g, radius, nodeOfPoint(g, q), q, inside, kH0, 0.5 * kH0), 1);
  EXPECT_EQ(independentLoops(g), 1);
  std::vector<int> component;
  EXPECT_EQ(connectedComponents(g, component), 1);
  ASSERT_EQ(radius.size(), g.nodes.size());
  for (std::size_t v = old_nodes; v < g.nodes.size(); ++v) {
    EXPECT_NEAR(g.nodes[v].x(), 0.0, 0.01); // on the left side's axis
    EXPECT_NEAR(g.nodes[v].y(), 0.0, 0.01);
    EXPECT_NEAR(radius[v], kTube, 0.01);    // the radius measured from its points
  }
  // The chain is joined to the two corner nodes, the skeleton's ends.
  const auto fresh = [&](int v) { return v >= static_cast<int>(old_nodes); };
  int joined = 0;
  for (const auto& e : g.edges)
    for (const int end : ends)
      if ((e[0] == end && fresh(e[1])) || (e[1] == end && fresh(e[0])))
        ++joined;
  EXPECT_EQ(joined, 2);
}

TEST(RecoverUncoveredTubes, LeavesATubeThatTheDataDoNotJoinToTheSkeleton)
{
  // The frame's skeleton closed all round, and a straight tube 0.5 outside its left side,
  // parallel to it, with empty space between: a second object, or a ghost of the scan.
  unit::Random rng(25);
  Points q;
  Graph g;
  layFrame(q, g, rng);
  closeLeftSide(g);
  unit::addTubeSurface(q, {-0.5, 0, 0.2}, {-0.5, 0, 1.8}, kTube, 2000, rng);
  std::vector<double> radius(g.nodes.size(), kTube);
  ASSERT_EQ(uncoveredClusters(nodeOfPoint(g, q), q, 0.5 * kH0).size(), 1u); // the lone tube, seen
  const Graph before = g;
  const unit::BruteForceSearch search(q);
  const InsideTest inside(search);
  EXPECT_EQ(recoverUncoveredTubes(g, radius, nodeOfPoint(g, q), q, inside, kH0, 0.5 * kH0), 0);
  EXPECT_EQ(g.nodes.size(), before.nodes.size());
  EXPECT_EQ(g.edges.size(), before.edges.size());
}

TEST(RecoverUncoveredTubes, AChainEndJoinsNoNodeBehindIt)
{
  // The frame's left side, uncovered from z = 1 to near its top corner only: below that its
  // points belong to a node of the skeleton off the axis (a branch that wandered, as on the
  // thinly scanned edge of a non-uniform cube), too far from the chain's lower end to join.
  // Two nodes at the top corner: one on the left side's axis above the chain's upper end,
  // and one beside it a little lower, which is nearer the lower end than anything ahead
  // of it. The lower end must not join it: that edge runs back along the chain.
  unit::Random rng(26);
  Points q;
  Graph g;
  layFrame(q, g, rng);
  // The top side's last node is the corner node, on the left side's axis (0, 0, 2).
  const int beside = unit::addChain(g, {0.14, 0.0, 1.75}, {0.19, 0.0, 1.75}, 2);
  const int wander = unit::addChain(g, {-0.9, 0.0, 0.5}, {-0.95, 0.0, 0.5}, 2);
  std::vector<int> node_of = nodeOfPoint(g, q);
  for (std::size_t j = 0; j < q.size(); ++j) {
    const Eigen::Vector3d& p = q[j];
    if (std::abs(p.x()) <= 1.5 * kTube && p.z() < 1.0 && node_of[j] < 0)
      node_of[j] = wander; // the lower part of the side, the wandering branch's
    else if (std::abs(p.x()) <= 1.5 * kTube && p.z() >= 1.0 && p.z() <= 1.85)
      node_of[j] = -1; // the uncovered part
  }
  const std::vector<UncoveredCluster> clusters = uncoveredClusters(node_of, q, 0.5 * kH0);
  ASSERT_EQ(clusters.size(), 1u);
  ASSERT_TRUE(isStraightTube(clusters[0], kH0));
  std::vector<double> radius(g.nodes.size(), kTube);
  // A junction's local radius: it sees the two tubes of the corner, and reaches further.
  radius[static_cast<std::size_t>(beside)] = radius[static_cast<std::size_t>(beside) + 1] = 0.25;
  const unit::BruteForceSearch search(q);
  const InsideTest inside(search);
  const std::size_t old_nodes = g.nodes.size();
  ASSERT_EQ(recoverUncoveredTubes(g, radius, node_of, q, inside, kH0, 0.5 * kH0), 1);
  // The chain's nodes are the new ones; its upper end joins the corner node, and no edge
  // links the chain to the node beside the corner.
  const auto fresh = [&](int v) { return v >= static_cast<int>(old_nodes); };
  int to_corner = 0, to_beside = 0;
  for (const auto& e : g.edges) {
    for (int k = 0; k < 2; ++k) {
      if (!fresh(e[k]) || fresh(e[1 - k]))
        continue;
      const int old = e[1 - k];
      to_corner += (g.nodes[static_cast<std::size_t>(old)] - kCorner[3]).norm() < 1e-9;
      to_beside += old == beside || old == beside + 1;
    }
  }
  EXPECT_EQ(to_corner, 1);
  EXPECT_EQ(to_beside, 0);
}

} // namespace
