/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/centerline.h>
#include <pcl_l1skeleton/synthetic/centerline_distance.h>
#include <pcl_l1skeleton/synthetic/sample_centerline.h>
#include <pcl_l1skeleton/synthetic/shapes.h>
#include <pcl_l1skeleton/synthetic/to_curve_skeleton.h>

#include "synthetic/brute_force.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

using namespace pcl::l1skeleton::synthetic;

namespace
{
/** \brief A centerline from node positions (radius r everywhere) and edges. */
Centerline
graph(const pcl::l1skeleton::Points& nodes, const std::vector<pcl::l1skeleton::Edge>& edges, double r = 0.1)
{
  Centerline c;
  c.nodes = nodes;
  c.radius.assign(nodes.size(), r);
  c.edges = edges;
  return c;
}

/** \brief One segment from a to b with radii ra, rb. */
Centerline
segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra, double rb)
{
  Centerline c = graph({a, b}, {{0, 1}});
  c.radius = {ra, rb};
  return c;
}
} // namespace

TEST(SyntheticCenterline, DistanceToASegmentByHand)
{
  // Axis along x from 0 to 2, radius 0.1 at x = 0 to 0.3 at x = 2.
  const Centerline c = segment({0, 0, 0}, {2, 0, 0}, 0.1, 0.3);
  double r = -1.0;
  // Beside the middle: the foot is (1, 0, 0), 3-4-5 triangle.
  EXPECT_NEAR(distanceToCenterline(c, {1, 3, 4}, &r), 5.0, 1e-12);
  EXPECT_NEAR(r, 0.2, 1e-12);
  // Beyond either end the closest point is the end.
  EXPECT_NEAR(distanceToCenterline(c, {-3, 4, 0}, &r), 5.0, 1e-12);
  EXPECT_NEAR(r, 0.1, 1e-12);
  EXPECT_NEAR(distanceToCenterline(c, {5, 0, 4}, &r), 5.0, 1e-12);
  EXPECT_NEAR(r, 0.3, 1e-12);
  // A quarter of the way: radius 0.15.
  EXPECT_NEAR(distanceToCenterline(c, {0.5, 0, -0.15}, &r), 0.15, 1e-12);
  EXPECT_NEAR(r, 0.15, 1e-12);
  EXPECT_NEAR(tubeClearance(c, {0.5, 0, -0.15}), 0.0, 1e-12);
  EXPECT_NEAR(tubeClearance(c, {1, 3, 4}), 4.8, 1e-12);
  EXPECT_NEAR(tubeClearance(c, {1, 0, 0}), -0.2, 1e-12);
  EXPECT_EQ(distanceToCenterline(c, {1, 0, 0}), 0.0);
}

TEST(SyntheticCenterline, DistanceTakesTheClosestEdge)
{
  // An L: (0,0,0)-(1,0,0) radius 0.1, then (1,0,0)-(1,1,0) with radius 0.1 to 0.5.
  Centerline c = graph({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {{0, 1}, {1, 2}});
  c.radius = {0.1, 0.1, 0.5};
  double r;
  // (0.5, 0.6, 0): 0.6 from the first edge, 0.5 from the second (foot (1, 0.6), radius 0.34).
  EXPECT_NEAR(distanceToCenterline(c, {0.5, 0.6, 0}, &r), 0.5, 1e-12);
  EXPECT_NEAR(r, 0.34, 1e-12);
  // The clearance is a minimum over edges of (distance - radius): 0.6-0.1 vs 0.5-0.34.
  EXPECT_NEAR(tubeClearance(c, {0.5, 0.6, 0}), 0.16, 1e-12);
  // No edge at all.
  const Centerline empty;
  EXPECT_EQ(distanceToCenterline(empty, {0, 0, 0}, &r), std::numeric_limits<double>::infinity());
  EXPECT_EQ(r, 0.0);
  EXPECT_EQ(tubeClearance(empty, {0, 0, 0}), std::numeric_limits<double>::infinity());
}

TEST(SyntheticCenterline, DistanceMatchesDenseSamplingOnEveryShape)
{
  // A second, obvious implementation: the nearest of many points along the edges.
  for (const Shape shape : allShapes()) {
    const Centerline c = makeShape(shape, 1);
    const std::vector<Eigen::Vector3d> dense = sampleCenterline(c, 1e-3);
    const Eigen::AlignedBox3d box = tubeBoundingBox(c);
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d p =
          box.min() + Eigen::Vector3d(std::fmod(0.37 * i, 1.0), std::fmod(0.61 * i, 1.0), std::fmod(0.83 * i, 1.0)).cwiseProduct(box.sizes());
      double nearest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& q : dense)
        nearest = std::min(nearest, (q - p).norm());
      const double d = distanceToCenterline(c, p);
      EXPECT_LE(d, nearest + 1e-12) << shapeName(shape);
      EXPECT_GE(d, nearest - 1e-3) << shapeName(shape); // half a step of sampling
    }
  }
}

TEST(SyntheticCenterline, SampleCenterlineByHand)
{
  const Centerline c = segment({0, 0, 0}, {1, 0, 0}, 0.1, 0.1);
  // ceil(1 / 0.3) = 4 steps of 0.25: both nodes and three interior points.
  const std::vector<Eigen::Vector3d> s = sampleCenterline(c, 0.3);
  ASSERT_EQ(s.size(), 5u);
  std::vector<double> xs;
  for (const Eigen::Vector3d& p : s) {
    EXPECT_EQ(p.y(), 0.0);
    xs.push_back(p.x());
  }
  std::sort(xs.begin(), xs.end());
  const double expected[] = {0.0, 0.25, 0.5, 0.75, 1.0};
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(xs[i], expected[i], 1e-15);
  EXPECT_EQ(sampleCenterline(c, 1.0).size(), 2u);   // exactly one step
  EXPECT_EQ(sampleCenterline(c, 0.999).size(), 3u); // two steps
  EXPECT_EQ(sampleCenterline(c, 10.0).size(), 2u);  // the nodes only
  EXPECT_TRUE(sampleCenterline(c, 0.0).empty());
  EXPECT_TRUE(sampleCenterline(c, -1.0).empty());
  EXPECT_TRUE(sampleCenterline(c, std::nan("")).empty());
  EXPECT_TRUE(sampleCenterline(c, std::numeric_limits<double>::infinity()).empty());
}

TEST(SyntheticCenterline, SamplesCoverEveryShapeWithinTheSpacing)
{
  for (const Shape shape : allShapes()) {
    const Centerline c = makeShape(shape);
    const double spacing = 0.05;
    const std::vector<Eigen::Vector3d> s = sampleCenterline(c, spacing);
    // Every sample is on the centerline; every point of the centerline is within half a
    // spacing of a sample (checked at the edge midpoints between consecutive samples).
    for (const Eigen::Vector3d& p : s)
      EXPECT_LT(distanceToCenterline(c, p), 1e-12) << shapeName(shape);
    for (const auto& e : c.edges) {
      const Eigen::Vector3d &a = c.nodes[e[0]], &b = c.nodes[e[1]];
      for (double t = 0.0; t <= 1.0; t += 0.01) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector3d& p : s)
          nearest = std::min(nearest, (p - (a + t * (b - a))).norm());
        ASSERT_LE(nearest, 0.5 * spacing + 1e-12) << shapeName(shape);
      }
    }
    // No more samples than the count that the spacing needs (each edge: ceil(L/h) - 1).
    std::size_t expected = c.nodes.size();
    for (const auto& e : c.edges)
      expected += static_cast<std::size_t>(std::ceil((c.nodes[e[0]] - c.nodes[e[1]]).norm() / spacing)) - 1;
    EXPECT_EQ(s.size(), expected) << shapeName(shape);
  }
}

TEST(SyntheticCenterline, TopologyOfHandMadeGraphs)
{
  // A triangle: one loop.
  const Centerline triangle = graph({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1}, {1, 2}, {2, 0}});
  EXPECT_EQ(numComponents(triangle), 1);
  EXPECT_EQ(numLoops(triangle), 1);
  EXPECT_EQ(numJunctions(triangle), 0);
  EXPECT_EQ(numEnds(triangle), 0);
  EXPECT_NEAR(totalLength(triangle), 2.0 + std::sqrt(2.0), 1e-12);
  // The complete graph on four nodes: 6 - 4 + 1 = 3 loops, four junctions of degree 3.
  const Centerline k4 = graph({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                              {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}});
  EXPECT_EQ(numLoops(k4), 3);
  EXPECT_EQ(numJunctions(k4), 4);
  EXPECT_EQ(nodeDegrees(k4), (std::vector<int>{3, 3, 3, 3}));
  // Two separate edges and an isolated node: three components, four ends.
  const Centerline parts = graph({{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {1, 2, 0}, {5, 5, 5}}, {{0, 1}, {2, 3}});
  EXPECT_EQ(numComponents(parts), 3);
  EXPECT_EQ(numLoops(parts), 0);
  EXPECT_EQ(numEnds(parts), 4);
  // Invalid edges are ignored by the counts rather than read out of bounds.
  const Centerline broken = graph({{0, 0, 0}, {1, 0, 0}}, {{0, 1}, {0, 7}, {-1, 0}});
  EXPECT_EQ(numComponents(broken), 1);
  EXPECT_EQ(numLoops(broken), 0);
  EXPECT_EQ(nodeDegrees(broken), (std::vector<int>{1, 1}));
}

TEST(SyntheticCenterline, CheckNamesWhatIsWrong)
{
  std::string error;
  const Centerline good = segment({0, 0, 0}, {1, 0, 0}, 0.1, 0.2);
  EXPECT_TRUE(checkCenterline(good, error)) << error;
  EXPECT_TRUE(error.empty());

  const auto expectError = [](const Centerline& c, const std::string& word) {
    std::string message;
    EXPECT_FALSE(checkCenterline(c, message));
    EXPECT_NE(message.find(word), std::string::npos) << message;
  };
  expectError(Centerline(), "no edge");
  Centerline c = good;
  c.radius.pop_back();
  expectError(c, "radii");
  c = good;
  c.nodes[1].x() = std::nan("");
  expectError(c, "node 1");
  c = good;
  c.radius[0] = 0.0;
  expectError(c, "radius");
  c = good;
  c.radius[1] = std::numeric_limits<double>::infinity();
  expectError(c, "radius");
  c = good;
  c.edges.push_back({0, 2});
  expectError(c, "edge 1");
  c = good;
  c.edges = {{1, 1}};
  expectError(c, "edge 0");
  c = good;
  c.edges.push_back({1, 0});
  expectError(c, "twice");
  c = good;
  c.nodes[1] = c.nodes[0];
  c.radius = {0.1, 0.1};
  expectError(c, "zero length");
  c = good;
  c.radius = {0.1, 1.2}; // changes by 1.1 along a length of 1
  expectError(c, "radius changes");
  c = good;
  c.nodes.push_back({3, 0, 0});
  c.radius.push_back(0.1);
  expectError(c, "node 2 has no edge");
}

TEST(SyntheticCenterline, TubeBoundingBoxHoldsTheNodesGrownByTheirRadius)
{
  const Centerline c = segment({0, 0, 0}, {2, 1, 0}, 0.1, 0.3);
  const Eigen::AlignedBox3d box = tubeBoundingBox(c);
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(-0.1, -0.1, -0.3)));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(2.3, 1.3, 0.3)));
  EXPECT_TRUE(tubeBoundingBox(Centerline()).isEmpty());
}

TEST(SyntheticCenterline, CurveSkeletonOfTheY)
{
  const Centerline y = makeY();
  const pcl::CurveSkeleton s = toCurveSkeleton(y);
  ASSERT_EQ(s.nodes.size(), y.nodes.size());
  ASSERT_EQ(s.edges.size(), y.edges.size());
  EXPECT_EQ(s.num_branches, 3);
  EXPECT_TRUE(s.point_to_node.empty());
  int junctions = 0;
  std::set<int> branches;
  for (std::size_t i = 0; i < y.nodes.size(); ++i) {
    EXPECT_FLOAT_EQ(s.node_radius[i], static_cast<float>(y.radius[i]));
    EXPECT_FLOAT_EQ(s.nodes[i].x, static_cast<float>(y.nodes[i].x()));
    EXPECT_FLOAT_EQ(s.nodes[i].z, static_cast<float>(y.nodes[i].z()));
    if (s.node_type[i] == pcl::SkeletonNodeType::Junction) {
      ++junctions;
      EXPECT_EQ(s.node_branch[i], -1);
    }
    else {
      EXPECT_EQ(s.node_type[i], pcl::SkeletonNodeType::End);
      branches.insert(s.node_branch[i]);
    }
  }
  EXPECT_EQ(junctions, 1);
  EXPECT_EQ(branches, (std::set<int>{0, 1, 2}));
}

TEST(SyntheticCenterline, CurveSkeletonBranchesOfEveryShape)
{
  for (const Shape shape : allShapes()) {
    const Centerline c = makeShape(shape);
    const pcl::CurveSkeleton s = toCurveSkeleton(c);
    const std::vector<int> degree = nodeDegrees(c);
    ASSERT_EQ(s.node_type.size(), c.nodes.size());
    ASSERT_EQ(s.node_branch.size(), c.nodes.size());
    ASSERT_EQ(s.node_radius.size(), c.nodes.size());
    // Branches counted by hand: every branch has two ends at nodes of degree != 2, except a
    // loop without any such node; so #branches = (sum of those degrees) / 2 (+1 per loop
    // component made of degree-2 nodes only, here the torus).
    int terminal_degrees = 0;
    for (const int d : degree)
      terminal_degrees += d != 2 ? d : 0;
    const int pure_loops = terminal_degrees == 0 ? 1 : 0;
    EXPECT_EQ(s.num_branches, terminal_degrees / 2 + pure_loops) << shapeName(shape);
    for (std::size_t i = 0; i < c.nodes.size(); ++i) {
      const auto expected = degree[i] == 1   ? pcl::SkeletonNodeType::End
                            : degree[i] == 2 ? pcl::SkeletonNodeType::Interior
                                             : pcl::SkeletonNodeType::Junction;
      EXPECT_EQ(s.node_type[i], expected);
      if (expected == pcl::SkeletonNodeType::Junction) {
        EXPECT_EQ(s.node_branch[i], -1);
      }
      else {
        EXPECT_GE(s.node_branch[i], 0);
        EXPECT_LT(s.node_branch[i], s.num_branches);
      }
    }
    // An edge between two nodes that are not junctions stays inside one branch.
    for (const pcl::Vertices& e : s.edges) {
      ASSERT_EQ(e.vertices.size(), 2u);
      const int a = e.vertices[0], b = e.vertices[1];
      if (s.node_branch[a] >= 0 && s.node_branch[b] >= 0) {
        EXPECT_EQ(s.node_branch[a], s.node_branch[b]) << shapeName(shape);
      }
    }
  }
}
