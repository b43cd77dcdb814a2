/*
 * Invariance of the whole method: every distance of the method is relative to the cloud, so
 * scaling and translating the input gives the same skeleton up to that transform; the same
 * seed gives the same output; permuting the points changes nothing beyond the random draw;
 * indices restrict the input.
 */
#include "method_test_utils.h"

#include <algorithm>
#include <numeric>
#include <random>

namespace
{
using l1test::syn::Shape;

constexpr std::size_t kPoints = 8000;

pcl::CurveSkeleton
run(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, std::uint64_t seed = 0, const pcl::IndicesPtr& indices = nullptr)
{
  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  skel.setInputCloud(cloud);
  if (indices)
    skel.setIndices(indices);
  skel.setSeed(seed);
  pcl::CurveSkeleton s;
  EXPECT_TRUE(skel.compute(s));
  return s;
}

// Largest distance from a node of a to the nearest node of b mapped back by (x - shift) / scale.
double
directedHausdorff(const pcl::CurveSkeleton& a, const pcl::CurveSkeleton& b, double scale, const Eigen::Vector3d& shift)
{
  double worst = 0.0;
  for (const auto& p : a.nodes) {
    double best = std::numeric_limits<double>::max();
    for (const auto& q : b.nodes) {
      const Eigen::Vector3d u = (Eigen::Vector3d(q.x, q.y, q.z) - shift) / scale;
      best = std::min(best, (Eigen::Vector3d(p.x, p.y, p.z) - u).norm());
    }
    worst = std::max(worst, best);
  }
  return worst;
}

struct Topology
{
  std::size_t nodes, edges;
  int junctions, ends;
};

Topology
topology(const pcl::CurveSkeleton& s)
{
  Topology t{s.nodes.size(), s.edges.size(), 0, 0};
  for (const auto type : s.node_type) {
    t.junctions += type == pcl::SkeletonNodeType::Junction;
    t.ends += type == pcl::SkeletonNodeType::End;
  }
  return t;
}

class TransformTest : public ::testing::TestWithParam<std::pair<double, double>>
{};

TEST_P(TransformTest, ScaledAndTranslatedInputGivesTheTransformedSkeleton)
{
  const auto [scale, offset] = GetParam();
  const auto truth = l1test::syn::makeShape(Shape::Y, 0);
  const auto points = l1test::syn::makeScan(truth, kPoints, l1test::preset("noise"), 3);
  const Eigen::Vector3d shift = Eigen::Vector3d::Constant(offset);
  const pcl::CurveSkeleton reference = run(l1test::toCloud(points));
  const pcl::CurveSkeleton moved = run(l1test::toCloud(points, scale, shift));
  l1test::expectValidSkeleton(moved, kPoints);
  const Topology a = topology(reference), b = topology(moved);
  EXPECT_EQ(a.junctions, b.junctions);
  EXPECT_EQ(a.ends, b.ends);
  EXPECT_EQ(a.edges + b.nodes, b.edges + a.nodes) << "same number of loops and components";
  // A scaled or shifted float cloud is not the exact image of the original (each coordinate
  // is rounded again), and the contraction amplifies such rounding like any small noise:
  // "the same skeleton" is the same topology with every node within the tube (radius 0.1)
  // of the other. Exact invariance is checked below with power-of-two scales.
  const double tolerance = 0.1 + 2.0 * std::abs(offset) * 6e-8 / scale;
  EXPECT_LT(directedHausdorff(reference, moved, scale, shift), tolerance);
  EXPECT_LT(directedHausdorff(moved, reference, 1.0 / scale, -shift / scale), tolerance * scale + 1e-12);
  // Thickness scales with the input.
  const auto median = [](std::vector<float> r) {
    std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
    return static_cast<double>(r[r.size() / 2]);
  };
  EXPECT_NEAR(median(moved.node_radius) / scale, median(reference.node_radius), 0.02);
}

INSTANTIATE_TEST_SUITE_P(Transforms,
                         TransformTest,
                         ::testing::Values(std::make_pair(1e-3, 0.0),
                                           std::make_pair(1e3, 0.0),
                                           std::make_pair(1.0, 1e5)));

TEST(Invariance, PowerOfTwoScalesGiveExactlyTheScaledSkeleton)
{
  // Multiplying floats by a power of two is exact: every distance of the method being
  // relative to the cloud, the skeleton must then be exactly the scaled one.
  const auto truth = l1test::syn::makeShape(Shape::Y, 0);
  const auto points = l1test::syn::makeScan(truth, kPoints, l1test::preset("noise"), 3);
  const pcl::CurveSkeleton reference = run(l1test::toCloud(points));
  for (const double scale : {1.0 / 1024.0, 4096.0}) {
    const pcl::CurveSkeleton scaled = run(l1test::toCloud(points, scale));
    ASSERT_EQ(scaled.nodes.size(), reference.nodes.size());
    for (std::size_t v = 0; v < reference.nodes.size(); ++v) {
      EXPECT_FLOAT_EQ(scaled.nodes[v].x, static_cast<float>(scale * reference.nodes[v].x));
      EXPECT_FLOAT_EQ(scaled.nodes[v].y, static_cast<float>(scale * reference.nodes[v].y));
      EXPECT_FLOAT_EQ(scaled.nodes[v].z, static_cast<float>(scale * reference.nodes[v].z));
    }
    ASSERT_EQ(scaled.edges.size(), reference.edges.size());
    for (std::size_t e = 0; e < reference.edges.size(); ++e)
      EXPECT_EQ(scaled.edges[e].vertices, reference.edges[e].vertices);
  }
}

TEST(Determinism, SameSeedSameOutputDifferentSeedDifferentSamples)
{
  const auto truth = l1test::syn::makeShape(Shape::Torus, 0);
  const auto cloud = l1test::toCloud(l1test::syn::makeScan(truth, kPoints, l1test::preset("noise"), 5));
  const pcl::CurveSkeleton a = run(cloud, 7), b = run(cloud, 7), c = run(cloud, 8);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t v = 0; v < a.nodes.size(); ++v) {
    EXPECT_EQ(a.nodes[v].x, b.nodes[v].x);
    EXPECT_EQ(a.nodes[v].y, b.nodes[v].y);
    EXPECT_EQ(a.nodes[v].z, b.nodes[v].z);
  }
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t e = 0; e < a.edges.size(); ++e)
    EXPECT_EQ(a.edges[e].vertices, b.edges[e].vertices);
  EXPECT_EQ(a.point_to_node, b.point_to_node);
  // Another seed draws other samples: the nodes move, the torus stays one loop.
  bool differs = a.nodes.size() != c.nodes.size();
  for (std::size_t v = 0; !differs && v < a.nodes.size(); ++v)
    differs = a.nodes[v].x != c.nodes[v].x;
  EXPECT_TRUE(differs);
  EXPECT_EQ(c.edges.size(), c.nodes.size()) << "one loop, one component";
}

TEST(Determinism, ThreadCountDoesNotChangeTheOutput)
{
  const auto truth = l1test::syn::makeShape(Shape::Y, 0);
  const auto cloud = l1test::toCloud(l1test::syn::makeScan(truth, kPoints, l1test::preset("outliers"), 2));
  std::vector<pcl::CurveSkeleton> out;
  for (const int threads : {1, 2, 3}) {
    pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
    skel.setInputCloud(cloud);
    skel.setNumberOfThreads(threads);
    out.emplace_back();
    ASSERT_TRUE(skel.compute(out.back()));
  }
  for (std::size_t k = 1; k < out.size(); ++k) {
    ASSERT_EQ(out[k].nodes.size(), out[0].nodes.size());
    for (std::size_t v = 0; v < out[0].nodes.size(); ++v) {
      EXPECT_EQ(out[k].nodes[v].x, out[0].nodes[v].x);
      EXPECT_EQ(out[k].nodes[v].y, out[0].nodes[v].y);
      EXPECT_EQ(out[k].nodes[v].z, out[0].nodes[v].z);
      EXPECT_EQ(out[k].node_radius[v], out[0].node_radius[v]);
    }
    ASSERT_EQ(out[k].edges.size(), out[0].edges.size());
    for (std::size_t e = 0; e < out[0].edges.size(); ++e)
      EXPECT_EQ(out[k].edges[e].vertices, out[0].edges[e].vertices);
  }
}

TEST(Permutation, PermutedPointsGiveTheSameSkeletonUpToTheRandomDraw)
{
  const auto truth = l1test::syn::makeShape(Shape::Y, 0);
  const auto points = l1test::syn::makeScan(truth, kPoints, l1test::preset("clean"), 4);
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(11);
  std::shuffle(order.begin(), order.end(), rng);
  pcl::l1skeleton::Points permuted;
  for (const auto i : order)
    permuted.push_back(points[i]);
  const pcl::CurveSkeleton a = run(l1test::toCloud(points)), b = run(l1test::toCloud(permuted));
  EXPECT_EQ(topology(a).junctions, topology(b).junctions);
  EXPECT_EQ(topology(a).ends, topology(b).ends);
  // Other samples, the same shape: every node of one lies within the tube of the other.
  EXPECT_LT(directedHausdorff(a, b, 1.0, Eigen::Vector3d::Zero()), 0.15);
  EXPECT_LT(directedHausdorff(b, a, 1.0, Eigen::Vector3d::Zero()), 0.15);
}

TEST(Indices, IndicesRestrictTheInput)
{
  // Two shapes side by side; the indices select the torus only.
  const auto torus = l1test::syn::makeShape(Shape::Torus, 0);
  const auto y = l1test::syn::makeShape(Shape::Y, 0);
  auto points = l1test::syn::makeScan(torus, kPoints, l1test::preset("clean"), 1);
  const std::size_t torus_points = points.size();
  for (const auto& p : l1test::syn::makeScan(y, kPoints, l1test::preset("clean"), 1))
    points.push_back(p + Eigen::Vector3d(6.0, 0.0, 0.0));
  auto indices = pcl::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < torus_points; ++i)
    indices->push_back(static_cast<pcl::index_t>(i));
  const pcl::CurveSkeleton s = run(l1test::toCloud(points), 0, indices);
  l1test::expectValidSkeleton(s, points.size());
  ASSERT_FALSE(s.nodes.empty());
  for (const auto& p : s.nodes)
    EXPECT_LT(p.x, 3.0) << "a node outside the selected points";
  EXPECT_EQ(s.edges.size(), s.nodes.size()) << "the torus alone: one loop";
  for (std::size_t i = torus_points; i < points.size(); ++i)
    EXPECT_EQ(s.point_to_node[i], -1) << "a point outside the indices mapped to a node";
}

} // namespace
