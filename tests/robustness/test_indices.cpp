/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
// setIndices with empty, repeated, out-of-range or partial index lists.

#include "robustness/robustness_checks.h"

#include <pcl_l1skeleton/synthetic/shapes.h>

#include <pcl/console/print.h>

#include <numeric>

using robust::Cloud;

namespace
{
class Indices : public ::testing::Test
{
protected:
  void
  SetUp() override
  {
    pcl::console::setVerbosityLevel(pcl::console::L_WARN);
    cloud_ = robust::toCloud(robust::scanOf(pcl::l1skeleton::synthetic::makeY(), 2000));
  }

  /** \brief compute() with the given indices, and what it printed. */
  robust::Run
  runWith(const pcl::Indices& indices, std::string* printed = nullptr)
  {
    pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
    skel.setInputCloud(cloud_);
    skel.setIndices(pcl::make_shared<pcl::Indices>(indices));
    skel.setSeed(7);
    robust::StderrCapture capture;
    auto run = robust::runChecked(skel, cloud_->size());
    if (printed)
      *printed = capture.text();
    return run;
  }

  /** \brief The first n indices. */
  pcl::Indices
  firstIndices(std::size_t n) const
  {
    pcl::Indices all(n);
    std::iota(all.begin(), all.end(), 0);
    return all;
  }

  Cloud::Ptr cloud_;
};
} // namespace

TEST_F(Indices, Empty)
{
  std::string printed;
  EXPECT_FALSE(runWith({}, &printed).ok);
  EXPECT_NE(printed.find("indices are empty"), std::string::npos) << printed;
}

TEST_F(Indices, OutOfRangeOrNegative)
{
  for (const pcl::index_t bad : {static_cast<pcl::index_t>(cloud_->size()),
                                 static_cast<pcl::index_t>(cloud_->size() + 1000), -1}) {
    SCOPED_TRACE(bad);
    auto indices = firstIndices(cloud_->size());
    indices[100] = bad;
    std::string printed;
    EXPECT_FALSE(runWith(indices, &printed).ok);
    EXPECT_NE(printed.find("out of range"), std::string::npos) << printed;
  }
}

TEST_F(Indices, RepeatedIndicesCountOnce)
{
  // Each point is used once however often it is listed: the skeleton is the one of the
  // distinct indices, and the repetition is reported.
  const auto once = runWith(firstIndices(cloud_->size()));
  ASSERT_TRUE(once.ok);
  pcl::Indices twice;
  for (std::size_t j = 0; j < cloud_->size(); ++j) {
    twice.push_back(static_cast<pcl::index_t>(j));
    if (j % 3 == 0)
      twice.push_back(static_cast<pcl::index_t>(j));
  }
  std::string printed;
  const auto repeated = runWith(twice, &printed);
  ASSERT_TRUE(repeated.ok);
  robust::expectIdentical(repeated.skeleton, once.skeleton);
  EXPECT_NE(printed.find("repeated"), std::string::npos) << printed;
}

TEST_F(Indices, PointsOutsideTheIndicesMapToNoNode)
{
  // Only the even points are used: the odd ones map to -1, and the point map still has an
  // entry for every point of the cloud.
  pcl::Indices even;
  for (std::size_t j = 0; j < cloud_->size(); j += 2)
    even.push_back(static_cast<pcl::index_t>(j));
  const auto run = runWith(even);
  ASSERT_TRUE(run.ok);
  std::size_t mapped = 0;
  for (std::size_t j = 0; j < cloud_->size(); ++j) {
    if (j % 2)
      EXPECT_EQ(run.skeleton.point_to_node[j], -1) << "point " << j;
    else
      mapped += run.skeleton.point_to_node[j] >= 0;
  }
  EXPECT_GT(mapped, even.size() / 2);
}

TEST_F(Indices, OnlyNonFiniteIndexedPoints)
{
  (*cloud_)[10].x = std::numeric_limits<float>::quiet_NaN();
  (*cloud_)[11].z = std::numeric_limits<float>::infinity();
  std::string printed;
  EXPECT_FALSE(runWith({10, 11, 10}, &printed).ok);
  EXPECT_NE(printed.find("no finite point"), std::string::npos) << printed;
}
