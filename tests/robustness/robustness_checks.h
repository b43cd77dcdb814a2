/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

// What every robustness test asks of L1MedialSkeleton::compute(): true with a valid
// skeleton, or false with an empty one, within a bounded time; and the clouds they feed it.

#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>
#include <pcl_l1skeleton/synthetic/scan.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace robust
{
/** \brief Whether this is the AddressSanitizer build (GCC defines a macro, clang has a
 *  feature test): runs there are ten to fifteen times slower, and RSS is not the heap. */
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kUnderAddressSanitizer = true;
#else
constexpr bool kUnderAddressSanitizer = false;
#endif
#else
constexpr bool kUnderAddressSanitizer = false;
#endif

/** \brief A run that takes longer than this has hung: the guard is generous on purpose;
 *  speed is measured elsewhere. Sanitizer builds run ten to fifteen times slower
 *  (AlmostAllOutliers: 3 s here, 38 s there), on CI machines shared with other jobs, so
 *  their guard is five times longer: a hang still fails it, long before CTest's timeout. */
constexpr double kHangGuardSeconds = kUnderAddressSanitizer ? 300.0 : 60.0;

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** \brief The structural invariants of a skeleton computed for a cloud of input_size points:
 *  edges of two distinct valid nodes, none twice; per-node vectors sized like the nodes;
 *  finite coordinates and radii; types that match the degrees; branch ids in range;
 *  point_to_node sized like the input with values in [-1, #nodes). */
inline void
expectValidSkeleton(const pcl::CurveSkeleton& s, std::size_t input_size)
{
  const std::size_t n = s.nodes.size();
  ASSERT_GT(n, 0u) << "a successful compute() returned no node";
  ASSERT_EQ(s.node_branch.size(), n);
  ASSERT_EQ(s.node_type.size(), n);
  ASSERT_EQ(s.node_radius.size(), n);
  ASSERT_EQ(s.point_to_node.size(), input_size);
  for (std::size_t v = 0; v < n; ++v) {
    EXPECT_TRUE(std::isfinite(s.nodes[v].x) && std::isfinite(s.nodes[v].y) &&
                std::isfinite(s.nodes[v].z))
        << "node " << v;
    EXPECT_TRUE(std::isfinite(s.node_radius[v]) && s.node_radius[v] >= 0.0f)
        << "radius of node " << v << ": " << s.node_radius[v];
    EXPECT_GE(s.node_branch[v], -1) << "node " << v;
    EXPECT_LT(s.node_branch[v], s.num_branches) << "node " << v;
  }
  std::vector<int> degree(n, 0);
  std::set<std::pair<std::size_t, std::size_t>> seen;
  for (std::size_t e = 0; e < s.edges.size(); ++e) {
    const auto& vs = s.edges[e].vertices;
    ASSERT_EQ(vs.size(), 2u) << "edge " << e;
    const auto a = static_cast<std::size_t>(vs[0]), b = static_cast<std::size_t>(vs[1]);
    ASSERT_LT(a, n) << "edge " << e;
    ASSERT_LT(b, n) << "edge " << e;
    ASSERT_NE(a, b) << "edge " << e << " is a loop";
    EXPECT_TRUE(seen.emplace(std::min(a, b), std::max(a, b)).second) << "edge " << e << " twice";
    ++degree[a];
    ++degree[b];
  }
  for (std::size_t v = 0; v < n; ++v) {
    const auto expected = degree[v] == 0   ? pcl::SkeletonNodeType::Isolated
                          : degree[v] == 1 ? pcl::SkeletonNodeType::End
                          : degree[v] == 2 ? pcl::SkeletonNodeType::Interior
                                           : pcl::SkeletonNodeType::Junction;
    EXPECT_EQ(s.node_type[v], expected) << "node " << v << " of degree " << degree[v];
  }
  for (std::size_t j = 0; j < input_size; ++j) {
    EXPECT_GE(s.point_to_node[j], -1) << "point " << j;
    EXPECT_LT(s.point_to_node[j], static_cast<int>(n)) << "point " << j;
  }
}

/** \brief What a failed compute() must leave: nothing at all. */
inline void
expectEmptySkeleton(const pcl::CurveSkeleton& s)
{
  EXPECT_TRUE(s.nodes.empty());
  EXPECT_EQ(s.nodes.width * s.nodes.height, 0u);
  EXPECT_TRUE(s.edges.empty());
  EXPECT_TRUE(s.node_branch.empty());
  EXPECT_TRUE(s.node_type.empty());
  EXPECT_TRUE(s.node_radius.empty());
  EXPECT_TRUE(s.point_to_node.empty());
  EXPECT_EQ(s.num_branches, 0);
}

/** \brief The outcome of one compute(). */
struct Run
{
  bool ok = false;
  pcl::CurveSkeleton skeleton;
  double seconds = 0.0;
};

/** \brief Run compute() on a configured skeletonizer, and check the contract: a valid
 *  skeleton on true, an empty one on false, and no hang (no longer than seconds_allowed).
 *  The output starts non-empty so that a failure which forgets to clear it is caught. */
template <typename PointT>
Run
runChecked(pcl::L1MedialSkeleton<PointT>& skel,
           std::size_t input_size,
           double seconds_allowed = kHangGuardSeconds)
{
  Run run;
  run.skeleton.nodes.push_back(pcl::PointXYZ(1.0f, 2.0f, 3.0f));
  run.skeleton.edges.resize(1);
  run.skeleton.point_to_node.assign(3, 0);
  run.skeleton.num_branches = 4;
  const auto start = std::chrono::steady_clock::now();
  run.ok = skel.compute(run.skeleton);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(run.seconds, seconds_allowed) << "compute() took " << run.seconds << " s";
  if (run.ok)
    expectValidSkeleton(run.skeleton, input_size);
  else
    expectEmptySkeleton(run.skeleton);
  return run;
}

/** \brief runChecked on a whole cloud with default parameters and a fixed seed. */
inline Run
runChecked(const Cloud::ConstPtr& cloud, int threads = 0)
{
  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  skel.setInputCloud(cloud);
  skel.setSeed(7);
  skel.setNumberOfThreads(threads);
  return runChecked(skel, cloud->size());
}

/** \brief A float cloud from double points, p -> scale * p + offset (in double, then
 *  rounded to float once). */
inline Cloud::Ptr
toCloud(const pcl::l1skeleton::Points& points,
        double scale = 1.0,
        const Eigen::Vector3d& offset = Eigen::Vector3d::Zero())
{
  Cloud::Ptr cloud(new Cloud);
  cloud->reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3d q = scale * p + offset;
    cloud->push_back(pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                   static_cast<float>(q.z())));
  }
  return cloud;
}

/** \brief Straight tube from (0, 0, 0) to (length, 0, 0) of the given radius. */
inline pcl::l1skeleton::synthetic::Centerline
straightTube(double length, double radius)
{
  pcl::l1skeleton::synthetic::Centerline c;
  c.nodes = {Eigen::Vector3d::Zero(), Eigen::Vector3d(length, 0.0, 0.0)};
  c.radius = {radius, radius};
  c.edges = {{0, 1}};
  return c;
}

/** \brief A clean scan of n points of a centerline. */
inline pcl::l1skeleton::Points
scanOf(const pcl::l1skeleton::synthetic::Centerline& c, std::size_t n, std::uint64_t seed = 1)
{
  return pcl::l1skeleton::synthetic::makeScan(c, n, pcl::l1skeleton::synthetic::Degradation{},
                                             seed);
}

/** \brief Bitwise equality of two skeletons: nodes, edges, attributes and point map. */
inline void
expectIdentical(const pcl::CurveSkeleton& a, const pcl::CurveSkeleton& b)
{
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t v = 0; v < a.nodes.size(); ++v) {
    // Bitwise: memcmp-like comparison of the floats (NaN would differ from itself).
    EXPECT_EQ(0, std::memcmp(a.nodes[v].data, b.nodes[v].data, 3 * sizeof(float))) << "node " << v;
    EXPECT_EQ(0, std::memcmp(&a.node_radius[v], &b.node_radius[v], sizeof(float)))
        << "radius " << v;
  }
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t e = 0; e < a.edges.size(); ++e)
    EXPECT_EQ(a.edges[e].vertices, b.edges[e].vertices) << "edge " << e;
  EXPECT_EQ(a.node_branch, b.node_branch);
  EXPECT_EQ(a.node_type, b.node_type);
  EXPECT_EQ(a.point_to_node, b.point_to_node);
  EXPECT_EQ(a.num_branches, b.num_branches);
}

/** \brief Captures what is written to stderr (PCL's console) while it lives. */
class StderrCapture
{
public:
  StderrCapture()
  {
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = ::dup(2);
    if (file_ && saved_ >= 0)
      ::dup2(::fileno(file_), 2);
  }
  ~StderrCapture() { restore(); }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture&
  operator=(const StderrCapture&) = delete;

  /** \brief Stop capturing and return everything written since construction. */
  std::string
  text()
  {
    restore();
    return text_;
  }

private:
  void
  restore()
  {
    if (saved_ < 0)
      return;
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
    if (file_) {
      std::rewind(file_);
      char buffer[4096];
      std::size_t got;
      while ((got = std::fread(buffer, 1, sizeof(buffer), file_)) > 0)
        text_.append(buffer, got);
      std::fclose(file_);
      file_ = nullptr;
    }
  }

  std::FILE* file_ = nullptr;
  int saved_ = -1;
  std::string text_;
};

} // namespace robust
