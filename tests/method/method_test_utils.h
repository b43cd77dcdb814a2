/*
 * Shared helpers of the whole-method tests: synthetic scans as PCL clouds, the skeleton's
 * invariants, and its scores against the known centerline.
 */
#pragma once

#include <pcl_l1skeleton/evaluation/skeleton_metrics.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>
#include <pcl_l1skeleton/synthetic/centerline_distance.h>
#include <pcl_l1skeleton/synthetic/degradation.h>
#include <pcl_l1skeleton/synthetic/scan.h>
#include <pcl_l1skeleton/synthetic/shapes.h>
#include <pcl_l1skeleton/synthetic/to_curve_skeleton.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>

namespace l1test
{
namespace syn = pcl::l1skeleton::synthetic;

inline syn::Degradation
preset(const std::string& name)
{
  syn::Degradation d;
  EXPECT_TRUE(syn::degradationPreset(name, d)) << name;
  return d;
}

template <typename PointT = pcl::PointXYZ>
typename pcl::PointCloud<PointT>::Ptr
toCloud(const pcl::l1skeleton::Points& points, double scale = 1.0, const Eigen::Vector3d& shift = Eigen::Vector3d::Zero())
{
  auto cloud = pcl::make_shared<pcl::PointCloud<PointT>>();
  cloud->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = scale * points[i] + shift;
    (*cloud)[i].x = static_cast<float>(p.x());
    (*cloud)[i].y = static_cast<float>(p.y());
    (*cloud)[i].z = static_cast<float>(p.z());
  }
  return cloud;
}

/** The graph invariants every skeleton must satisfy, whatever its quality. */
inline void
expectValidSkeleton(const pcl::CurveSkeleton& s, std::size_t input_size)
{
  const std::size_t n = s.nodes.size();
  ASSERT_EQ(s.node_branch.size(), n);
  ASSERT_EQ(s.node_type.size(), n);
  ASSERT_EQ(s.node_radius.size(), n);
  ASSERT_EQ(s.point_to_node.size(), input_size);
  std::set<std::pair<int, int>> seen;
  std::vector<int> degree(n, 0);
  for (const auto& e : s.edges) {
    ASSERT_EQ(e.vertices.size(), 2u);
    const int a = static_cast<int>(e.vertices[0]), b = static_cast<int>(e.vertices[1]);
    ASSERT_GE(a, 0);
    ASSERT_GE(b, 0);
    ASSERT_LT(a, static_cast<int>(n));
    ASSERT_LT(b, static_cast<int>(n));
    ASSERT_NE(a, b) << "self-loop";
    EXPECT_TRUE(seen.insert({std::min(a, b), std::max(a, b)}).second) << "duplicate edge " << a << "-" << b;
    const auto& pa = s.nodes[static_cast<std::size_t>(a)];
    const auto& pb = s.nodes[static_cast<std::size_t>(b)];
    EXPECT_GT(std::hypot(pa.x - pb.x, pa.y - pb.y, pa.z - pb.z), 0.0f) << "zero-length edge";
    ++degree[static_cast<std::size_t>(a)];
    ++degree[static_cast<std::size_t>(b)];
  }
  for (std::size_t v = 0; v < n; ++v) {
    EXPECT_TRUE(std::isfinite(s.nodes[v].x) && std::isfinite(s.nodes[v].y) && std::isfinite(s.nodes[v].z));
    EXPECT_GE(s.node_radius[v], 0.0f);
    const auto expected = degree[v] == 0   ? pcl::SkeletonNodeType::Isolated
                          : degree[v] == 1 ? pcl::SkeletonNodeType::End
                          : degree[v] == 2 ? pcl::SkeletonNodeType::Interior
                                           : pcl::SkeletonNodeType::Junction;
    EXPECT_EQ(s.node_type[v], expected) << "node " << v;
    if (expected == pcl::SkeletonNodeType::Junction)
      EXPECT_EQ(s.node_branch[v], -1);
    else
      EXPECT_TRUE(s.node_branch[v] >= 0 && s.node_branch[v] < s.num_branches) << "node " << v;
  }
  for (const int m : s.point_to_node)
    EXPECT_TRUE(m >= -1 && m < static_cast<int>(n));
}

/** Skeleton of a synthetic scan of shape with the given degradation, library defaults. */
struct Run
{
  syn::Centerline truth;
  pcl::l1skeleton::Points points;
  pcl::CurveSkeleton skeleton;
  pcl::l1skeleton::evaluation::SkeletonMetrics metrics;
  bool ok = false;
};

/** The relaxation of Eq. (4) as it stands: each iteration moves a sample by the step itself. */
constexpr double kPaperRelaxation = 1.0;
/** The cap on the iterations per stage that went with it: the library's default before the
 *  over-relaxation. */
constexpr int kPaperIterationsPerStage = 30;

/** The contraction of the paper (kPaperRelaxation, kPaperIterationsPerStage). Tests of one
 *  graph rule on a scan where that rule was seen to matter run with it, so that their
 *  scenario does not depend on the draw the default contraction makes. */
inline void
paperContraction(pcl::L1MedialSkeleton<pcl::PointXYZ>& skel)
{
  skel.setRelaxation(kPaperRelaxation);
  skel.setMaxIterationsPerStage(kPaperIterationsPerStage);
}

inline Run
skeletonizeShape(syn::Shape shape, const std::string& degradation, std::size_t n, std::uint64_t seed = 1,
                 void (*configure)(pcl::L1MedialSkeleton<pcl::PointXYZ>&) = nullptr)
{
  Run run;
  run.truth = syn::makeShape(shape, 0);
  run.points = syn::makeScan(run.truth, n, preset(degradation), seed);
  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  if (configure)
    configure(skel);
  skel.setInputCloud(toCloud(run.points));
  run.ok = skel.compute(run.skeleton);
  run.metrics = pcl::l1skeleton::evaluation::evaluate(run.skeleton, syn::toCurveSkeleton(run.truth),
                                                      pcl::l1skeleton::evaluation::MetricsOptions{});
  return run;
}

/** Fraction of skeleton nodes inside the true tube (distance to the centerline at most the
 *  local tube radius, times a slack factor). */
inline double
fractionOfNodesInsideTube(const pcl::CurveSkeleton& s, const syn::Centerline& truth, double slack = 1.0)
{
  if (s.nodes.empty())
    return 0.0;
  std::size_t inside = 0;
  for (const auto& p : s.nodes) {
    double r = 0.0;
    const double d = syn::distanceToCenterline(truth, Eigen::Vector3d(p.x, p.y, p.z), &r);
    inside += d <= slack * r;
  }
  return static_cast<double>(inside) / static_cast<double>(s.nodes.size());
}

} // namespace l1test
