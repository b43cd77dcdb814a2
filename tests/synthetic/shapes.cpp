/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/centerline.h>
#include <pcl_l1skeleton/synthetic/shapes.h>

#include "synthetic/brute_force.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <set>
#include <string>

using namespace pcl::l1skeleton::synthetic;

namespace
{
struct Expected
{
  Shape shape;
  int loops, junctions, ends;
};

// The topology each shape is meant to have (from its definition, not from a run).
const Expected kExpected[] = {
  {Shape::Torus, 1, 0, 0},
  {Shape::Helix, 0, 0, 2},
  {Shape::Y, 0, 1, 3},
  {Shape::Figure, 0, 2, 5},
  {Shape::Star, 0, 1, 8},
  {Shape::Ladder, 2, 6, 4},
  {Shape::CubeWireframe, 5, 8, 0},
};

/** \brief A point of the centerline: on edge `edge`, at `s` from the edge's first node. */
struct AxisPoint
{
  Eigen::Vector3d p;
  double r;
  std::size_t edge;
  double s;
};

/** \brief Points along every edge, at most h apart, with their interpolated radius. */
std::vector<AxisPoint>
axisPoints(const Centerline& c, double h)
{
  std::vector<AxisPoint> points;
  for (std::size_t k = 0; k < c.edges.size(); ++k) {
    const auto& e = c.edges[k];
    const double length = (c.nodes[e[1]] - c.nodes[e[0]]).norm();
    const int steps = static_cast<int>(std::ceil(length / h));
    for (int j = 0; j <= steps; ++j) {
      const double t = static_cast<double>(j) / steps;
      points.push_back({c.nodes[e[0]] + t * (c.nodes[e[1]] - c.nodes[e[0]]),
                        c.radius[e[0]] + t * (c.radius[e[1]] - c.radius[e[0]]),
                        k,
                        t * length});
    }
  }
  return points;
}

/** \brief Pairs of points of the centerline closer than their summed radii although the
 *  centerline between them is long: tubes that touch away from a joint (spurious contacts).
 *  "Long" is at least 4.5 times the summed radii: two straight branches leaving a joint at 26
 *  degrees or more are then at least 4.5 sin(13 deg) > 1 times their summed radii apart. */
int
spuriousContacts(const Centerline& c, std::string& first)
{
  const auto geodesic = brute::geodesicMatrix(c);
  const std::vector<AxisPoint> points = axisPoints(c, 0.01);
  std::vector<double> length(c.edges.size());
  for (std::size_t k = 0; k < c.edges.size(); ++k)
    length[k] = (c.nodes[c.edges[k][1]] - c.nodes[c.edges[k][0]]).norm();
  int contacts = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const AxisPoint& a = points[i];
    const auto& e = c.edges[a.edge];
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const AxisPoint& b = points[j];
      if (a.edge == b.edge)
        continue; // on one straight segment
      const double radii = a.r + b.r;
      if ((a.p - b.p).norm() >= radii)
        continue;
      // Along the graph: leave each edge by one of its nodes.
      const auto& f = c.edges[b.edge];
      const double to_a[2] = {a.s, length[a.edge] - a.s};
      const double to_b[2] = {b.s, length[b.edge] - b.s};
      double along = std::numeric_limits<double>::infinity();
      for (int u = 0; u < 2; ++u)
        for (int v = 0; v < 2; ++v)
          along = std::min(along, to_a[u] + geodesic[e[u]][f[v]] + to_b[v]);
      if (along >= 4.5 * radii && contacts++ == 0)
        first = "edges " + std::to_string(a.edge) + " and " + std::to_string(b.edge) + ": " +
                std::to_string((a.p - b.p).norm()) + " apart, radii " + std::to_string(radii) +
                ", " + std::to_string(along) + " along the centerline";
    }
  }
  return contacts;
}
} // namespace

TEST(SyntheticShapes, NamesRoundTrip)
{
  const std::vector<std::string> names{"torus", "helix", "y", "figure", "star", "ladder", "cube", "tree"};
  const std::vector<Shape> shapes = allShapes();
  ASSERT_EQ(shapes.size(), names.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    EXPECT_EQ(shapeName(shapes[i]), names[i]);
    Shape s;
    ASSERT_TRUE(shapeFromName(names[i], s));
    EXPECT_EQ(s, shapes[i]);
  }
  Shape s = Shape::Torus;
  EXPECT_FALSE(shapeFromName("Torus", s));
  EXPECT_FALSE(shapeFromName("", s));
  EXPECT_FALSE(shapeFromName("cube wireframe", s));
  EXPECT_EQ(s, Shape::Torus);
}

TEST(SyntheticShapes, EveryShapeIsValidAndConnected)
{
  for (const Shape shape : allShapes()) {
    const Centerline c = makeShape(shape);
    std::string error;
    EXPECT_TRUE(checkCenterline(c, error)) << shapeName(shape) << ": " << error;
    EXPECT_EQ(numComponents(c), 1) << shapeName(shape);
    // Sizes of about 1: the bounding box diagonal between 1 and 5.
    const double diagonal = tubeBoundingBox(c).diagonal().norm();
    EXPECT_GT(diagonal, 1.0) << shapeName(shape);
    EXPECT_LT(diagonal, 5.0) << shapeName(shape);
  }
}

TEST(SyntheticShapes, LoopsJunctionsAndEnds)
{
  for (const Expected& e : kExpected) {
    const Centerline c = makeShape(e.shape);
    EXPECT_EQ(numLoops(c), e.loops) << shapeName(e.shape);
    EXPECT_EQ(numJunctions(c), e.junctions) << shapeName(e.shape);
    EXPECT_EQ(numEnds(c), e.ends) << shapeName(e.shape);
  }
  EXPECT_EQ(numLoops(makeTree(0)), 0);
}

TEST(SyntheticShapes, JunctionDegrees)
{
  const std::vector<int> star = nodeDegrees(makeStar());
  EXPECT_EQ(*std::max_element(star.begin(), star.end()), 8);
  const std::vector<int> cube = nodeDegrees(makeCubeWireframe());
  EXPECT_EQ(cube, std::vector<int>(8, 3));
  const std::vector<int> y = nodeDegrees(makeY());
  EXPECT_EQ(std::count(y.begin(), y.end(), 3), 1);
  // The figure: hips of degree 3 (body, two legs), chest of degree 4 (body, neck, two arms).
  std::vector<int> figure = nodeDegrees(makeFigure());
  figure.erase(std::remove_if(figure.begin(), figure.end(), [](int d) { return d < 3; }), figure.end());
  std::sort(figure.begin(), figure.end());
  EXPECT_EQ(figure, (std::vector<int>{3, 4}));
}

TEST(SyntheticShapes, SizesAndRadiiAsDocumented)
{
  const Centerline torus = makeTorus();
  EXPECT_EQ(torus.edges.size(), 128u);
  for (std::size_t i = 0; i < torus.nodes.size(); ++i) {
    EXPECT_NEAR(torus.nodes[i].head<2>().norm(), 1.0, 1e-12);
    EXPECT_EQ(torus.nodes[i].z(), 0.0);
    EXPECT_EQ(torus.radius[i], 0.2);
  }
  // Three turns of a helix of radius 0.5: the azimuth winds 6 pi.
  const Centerline helix = makeHelix();
  double winding = 0.0;
  for (const auto& e : helix.edges) {
    const Eigen::Vector3d &a = helix.nodes[e[0]], &b = helix.nodes[e[1]];
    winding += std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
  }
  EXPECT_NEAR(std::abs(winding), 6.0 * M_PI, 1e-9);
  // The Y's arms have three different lengths.
  const Centerline y = makeY();
  std::set<double> lengths;
  for (const auto& e : y.edges)
    lengths.insert(std::round(1e6 * (y.nodes[e[0]] - y.nodes[e[1]]).norm()));
  EXPECT_EQ(lengths.size(), 3u);
  // The figure's body is much thicker than its limbs.
  const Centerline figure = makeFigure();
  EXPECT_NEAR(*std::max_element(figure.radius.begin(), figure.radius.end()), 0.25, 1e-12);
  EXPECT_NEAR(*std::min_element(figure.radius.begin(), figure.radius.end()), 0.06, 1e-12);
  // The star's arms have length 1 from one centre.
  const Centerline star = makeStar(5);
  EXPECT_EQ(star.edges.size(), 5u);
  EXPECT_NEAR(totalLength(star), 5.0, 1e-12);
  EXPECT_EQ(numJunctions(star), 1);
  // Fewer than three arms, or segments, give an empty (invalid) centerline.
  std::string error;
  EXPECT_FALSE(checkCenterline(makeStar(2), error));
  EXPECT_FALSE(checkCenterline(makeTorus(2), error));
  EXPECT_TRUE(checkCenterline(makeTorus(3), error));
}

TEST(SyntheticShapes, TubesTouchOnlyAtJoints)
{
  for (const Shape shape : allShapes()) {
    for (std::uint64_t seed = 0; seed < (shape == Shape::Tree ? 6u : 1u); ++seed) {
      std::string first;
      EXPECT_EQ(spuriousContacts(makeShape(shape, seed), first), 0)
          << shapeName(shape) << " seed " << seed << ": " << first;
    }
  }
}

TEST(SyntheticShapes, SpuriousContactCheckCanFail)
{
  // Two rods 0.15 apart with radius 0.1, joined at one end only by a short rung: their far
  // ends touch (a test that took the nearest nodes of two edges would miss it).
  Centerline c;
  c.nodes = {{0, 0, 0}, {2, 0, 0}, {2, 0.15, 0}, {0, 0.15, 0}};
  c.radius.assign(4, 0.1);
  c.edges = {{0, 1}, {1, 2}, {2, 3}};
  std::string first;
  EXPECT_GT(spuriousContacts(c, first), 0);
}

TEST(SyntheticShapes, TreeHasFourLevelsAndThinningRadii)
{
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const Centerline tree = makeTree(seed);
    std::string error;
    ASSERT_TRUE(checkCenterline(tree, error)) << error;
    EXPECT_EQ(numComponents(tree), 1);
    EXPECT_EQ(numLoops(tree), 0);
    EXPECT_NEAR(*std::max_element(tree.radius.begin(), tree.radius.end()), 0.08, 1e-12);
    EXPECT_NEAR(*std::min_element(tree.radius.begin(), tree.radius.end()), 0.03, 1e-12);
    // Breadth-first from the base of the trunk (the lowest node): the radius never grows
    // going outwards, and some end lies behind three junctions (trunk, branch, sub-branch).
    const std::vector<int> degree = nodeDegrees(tree);
    std::vector<std::vector<int>> adjacency(tree.nodes.size());
    for (const auto& e : tree.edges) {
      adjacency[e[0]].push_back(e[1]);
      adjacency[e[1]].push_back(e[0]);
    }
    int root = 0;
    for (std::size_t i = 0; i < tree.nodes.size(); ++i)
      if (tree.nodes[i].z() < tree.nodes[root].z())
        root = static_cast<int>(i);
    EXPECT_EQ(degree[root], 1);
    std::vector<int> junctions_above(tree.nodes.size(), -1);
    std::queue<int> queue;
    junctions_above[root] = 0;
    queue.push(root);
    int deepest = 0;
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop();
      for (const int j : adjacency[i]) {
        if (junctions_above[j] >= 0)
          continue;
        EXPECT_LE(tree.radius[j], tree.radius[i] + 1e-15);
        junctions_above[j] = junctions_above[i] + (degree[i] >= 3 ? 1 : 0);
        deepest = std::max(deepest, junctions_above[j]);
        queue.push(j);
      }
    }
    EXPECT_GE(deepest, 3) << "seed " << seed;
    EXPECT_GE(numJunctions(tree), 10) << "seed " << seed;
  }
}

TEST(SyntheticShapes, TreeIsDeterministicPerSeed)
{
  const Centerline a = makeTree(11), b = makeTree(11), c = makeTree(12);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    EXPECT_EQ(a.nodes[i], b.nodes[i]);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_TRUE(a.nodes.size() != c.nodes.size() ||
              !std::equal(a.nodes.begin(), a.nodes.end(), c.nodes.begin()));
  // makeShape passes the seed to the tree only.
  EXPECT_EQ(makeShape(Shape::Tree, 11).nodes.size(), a.nodes.size());
  EXPECT_EQ(makeShape(Shape::Torus, 11).nodes, makeShape(Shape::Torus, 12).nodes);
}
