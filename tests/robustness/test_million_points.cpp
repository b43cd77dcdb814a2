/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
// One million points (CTest label "large"). With the default parameters a million-point
// cloud takes 40 s or more on two cores (docs/benchmark.md), so these tests bound the work
// with the parameters a user has for it: a fixed number of samples, few stages and
// iterations, and a small density radius h_d, which is also the contact distance of the
// graph assembly (the number of input neighbours of every input point grows with it).
// They check that the whole pipeline then stays correct, bounded in time, and linear in
// memory at that size.

#include "robustness/robustness_checks.h"

#include <pcl_l1skeleton/evaluation/report_child.h>

#include <pcl/console/print.h>

#include <cmath>
#include <string>

using robust::Cloud;

namespace
{
using robust::kUnderAddressSanitizer;

constexpr double kLength = 4.0;
constexpr double kRadius = 0.1;
constexpr std::size_t kMillion = 1000000;
/** \brief Wall time allowed for one compute() on a million points with the bounded
 *  parameters: about four times what a release build takes on two cores, so only a
 *  regression (or a hang) fails it; an instrumented build is several times slower. */
constexpr double kSecondsAllowed = kUnderAddressSanitizer ? 900.0 : 240.0;
/** \brief Bytes a run may allocate per input point on top of its input cloud with the
 *  bounded parameters: its double-precision copy (24 bytes), the grid search, the density
 *  weights, the per-point node map and the contact lists, with room for growth. */
constexpr double kBytesPerPointAllowed = 600.0;

/** \brief A clean scan of the straight tube from the origin along x (length kLength,
 *  radius kRadius, with its end caps) of n points. */
Cloud::Ptr
tubeCloud(std::size_t n)
{
  return robust::toCloud(robust::scanOf(robust::straightTube(kLength, kRadius), n));
}

/** \brief The bounded configuration: 300 samples (a sixth of what the defaults draw from
 *  a small cloud), 8 stages of at most 10 iterations, h_d = h0 / 10 (the default is h0 / 2). */
void
boundWork(pcl::L1MedialSkeleton<pcl::PointXYZ>& skel, int threads)
{
  skel.setSampleCount(300);
  skel.setMaxStages(8);
  skel.setMaxIterationsPerStage(10);
  skel.setDensityRadiusRatio(0.1);
  skel.setSeed(11);
  skel.setNumberOfThreads(threads);
}

double
mib(double bytes)
{
  return bytes / (1024.0 * 1024.0);
}

/** \brief Peak resident memory that compute() on a tube of n points adds to its process:
 *  the peak of a child that runs it minus the peak of a child that does nothing, both
 *  forked with the cloud already built. */
bool
extraPeakBytes(std::size_t n, double& bytes, std::string& error)
{
  const Cloud::ConstPtr cloud = tubeCloud(n);
  pcl::l1skeleton::evaluation::ChildRun idle, run;
  if (!pcl::l1skeleton::evaluation::runInChild([](std::string&) { return true; }, idle, error))
    return false;
  const auto work = [&cloud](std::string& output) {
    pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
    skel.setInputCloud(cloud);
    boundWork(skel, 2);
    pcl::CurveSkeleton skeleton;
    if (!skel.compute(skeleton)) {
      output = "compute() failed";
      return false;
    }
    output = std::to_string(skeleton.nodes.size()) + " nodes";
    return true;
  };
  if (!pcl::l1skeleton::evaluation::runInChild(work, run, error))
    return false;
  bytes = (run.peak_rss_mib - idle.peak_rss_mib) * 1024.0 * 1024.0;
  std::printf("%zu points: %s in %.1f s, peak %.1f MiB above an idle child (%.0f bytes/point)\n",
              n, run.output.c_str(), run.wall_seconds, mib(bytes),
              bytes / static_cast<double>(n));
  return true;
}

class MillionPoints : public ::testing::Test
{
protected:
  void
  SetUp() override
  {
    pcl::console::setVerbosityLevel(pcl::console::L_WARN);
  }
};

} // namespace

// First in the file: runInChild forks, which must happen before this process starts an
// OpenMP thread pool (the test below starts one) when the tests run in one process.
TEST_F(MillionPoints, PeakMemoryIsLinearInTheInputSize)
{
  if (kUnderAddressSanitizer)
    GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine of freed blocks make "
                    "the resident set size meaningless as a measure of the library's memory";
  // Linear: four times the points may cost at most 4 x 1.25 times the memory. Fixed costs
  // (thread stacks, allocator arenas) only make the ratio smaller; a cost that grows with
  // the number of neighbours of a point, which grows like n^(1/3) when h0 ~ d_bb/cbrt(n),
  // gives 4^(4/3) = 6.3.
  double quarter = 0.0, full = 0.0;
  std::string error;
  ASSERT_TRUE(extraPeakBytes(kMillion / 4, quarter, error)) << error;
  ASSERT_TRUE(extraPeakBytes(kMillion, full, error)) << error;
  EXPECT_LE(full / static_cast<double>(kMillion), kBytesPerPointAllowed)
      << mib(full) << " MiB for a million points";
  EXPECT_LE(full, 4.0 * 1.25 * quarter)
      << mib(quarter) << " MiB at 250000 points, " << mib(full) << " MiB at a million";
}

TEST_F(MillionPoints, ATubeGivesItsAxisWithinBoundedTime)
{
  const Cloud::ConstPtr cloud = tubeCloud(kMillion);
  ASSERT_EQ(cloud->size(), kMillion);
  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  skel.setInputCloud(cloud);
  boundWork(skel, 0);
  const auto run = robust::runChecked(skel, kMillion, kSecondsAllowed);
  std::printf("a million points: %zu nodes, %zu edges in %.1f s\n", run.skeleton.nodes.size(),
              run.skeleton.edges.size(), run.seconds);
  ASSERT_TRUE(run.ok);

  // The tube is one open curve: a single path through every node.
  const auto& s = run.skeleton;
  EXPECT_EQ(s.edges.size() + 1, s.nodes.size()) << "not a tree, or not connected";
  std::size_t ends = 0, junctions = 0;
  for (const auto type : s.node_type) {
    ends += type == pcl::SkeletonNodeType::End ? 1 : 0;
    junctions += type == pcl::SkeletonNodeType::Junction ? 1 : 0;
  }
  EXPECT_EQ(ends, 2u);
  EXPECT_EQ(junctions, 0u);

  // Every node inside the tube (its surface is kRadius from the axis, the caps included),
  // and the nodes cover most of the axis.
  double lo = kLength, hi = 0.0;
  for (const auto& p : s.nodes) {
    const double along = std::clamp(static_cast<double>(p.x), 0.0, kLength);
    const double off = std::sqrt((p.x - along) * (p.x - along) + double(p.y) * p.y +
                                 double(p.z) * p.z);
    EXPECT_LT(off, kRadius) << "node " << p << " is outside the tube";
    lo = std::min(lo, static_cast<double>(p.x));
    hi = std::max(hi, static_cast<double>(p.x));
  }
  EXPECT_GT(hi - lo, 0.8 * kLength) << "the skeleton covers x in [" << lo << ", " << hi << "]";

  // A clean scan has no outlier: (almost) every point belongs to a node.
  std::size_t mapped = 0;
  for (const int v : s.point_to_node)
    mapped += v >= 0 ? 1 : 0;
  EXPECT_GE(mapped, kMillion * 99 / 100);
}
