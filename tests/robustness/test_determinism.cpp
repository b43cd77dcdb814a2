/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
// The same input, parameters and seed give the same skeleton bit for bit, whatever the
// number of threads, run after run, with the library's own search or an injected KdTree.

#include "robustness/robustness_checks.h"

#include <pcl_l1skeleton/synthetic/shapes.h>

#include <pcl/console/print.h>
#include <pcl/search/kdtree.h>

using robust::Cloud;

namespace
{
/** \brief A noisy Y with outliers and a missing view: every phase of the method has work. */
Cloud::Ptr
degradedY()
{
  pcl::l1skeleton::synthetic::Degradation d;
  d.noise = 0.004;
  d.outliers = 0.03;
  d.views = 2;
  return robust::toCloud(
      pcl::l1skeleton::synthetic::makeScan(pcl::l1skeleton::synthetic::makeY(), 1500, d, 11));
}

robust::Run
runWith(const Cloud::ConstPtr& cloud, int threads, bool kdtree, std::uint64_t seed = 5)
{
  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  skel.setInputCloud(cloud);
  skel.setSeed(seed);
  // Fewer samples than the 1500 points (the default minimum would take them all), so that
  // the seed draws a subset and the comparison of seeds below means something.
  skel.setMinSampleCount(300);
  skel.setNumberOfThreads(threads);
  if (kdtree)
    skel.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  return robust::runChecked(skel, cloud->size());
}

class Determinism : public ::testing::TestWithParam<bool>
{
protected:
  void
  SetUp() override
  {
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  }
};
} // namespace

TEST_P(Determinism, SameSkeletonWithAnyThreadCountAndRunAfterRun)
{
  const auto cloud = degradedY();
  const auto one = runWith(cloud, 1, GetParam());
  ASSERT_TRUE(one.ok);
  for (const int threads : {2, 4, 2}) {
    SCOPED_TRACE(threads);
    const auto many = runWith(cloud, threads, GetParam());
    ASSERT_TRUE(many.ok);
    robust::expectIdentical(many.skeleton, one.skeleton);
  }
  // The comparison can fail: another seed draws other samples, and other nodes.
  const auto other = runWith(cloud, 2, GetParam(), 6);
  ASSERT_TRUE(other.ok);
  bool differ = other.skeleton.nodes.size() != one.skeleton.nodes.size();
  for (std::size_t v = 0; !differ && v < one.skeleton.nodes.size(); ++v)
    differ = other.skeleton.nodes[v].getVector3fMap() != one.skeleton.nodes[v].getVector3fMap();
  EXPECT_TRUE(differ);
}

INSTANTIATE_TEST_SUITE_P(Search,
                         Determinism,
                         ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& search) {
                           return search.param ? "InjectedKdTree" : "OwnGrid";
                         });
