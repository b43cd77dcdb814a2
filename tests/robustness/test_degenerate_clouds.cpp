/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
// Clouds that have no curve skeleton, or barely enough points for one: compute() must
// return a valid skeleton or fail cleanly, saying why, and never crash or hang.

#include "robustness/robustness_checks.h"

#include <pcl_l1skeleton/synthetic/shapes.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <limits>

using robust::Cloud;
using robust::runChecked;

namespace
{
class DegenerateClouds : public ::testing::Test
{
protected:
  void
  SetUp() override
  {
    pcl::console::setVerbosityLevel(pcl::console::L_WARN);
  }
};

Cloud::Ptr
cloudOf(std::initializer_list<pcl::PointXYZ> points)
{
  Cloud::Ptr cloud(new Cloud);
  for (const auto& p : points)
    cloud->push_back(p);
  return cloud;
}

/** \brief A failing run must print why: PCL_ERROR with the class and the reason. */
void
expectFailureExplained(const Cloud::ConstPtr& cloud, const std::string& reason)
{
  robust::StderrCapture capture;
  const auto run = runChecked(cloud);
  const std::string text = capture.text();
  EXPECT_FALSE(run.ok);
  EXPECT_NE(text.find("[pcl::L1MedialSkeleton::compute]"), std::string::npos) << text;
  EXPECT_NE(text.find(reason), std::string::npos) << "expected '" << reason << "' in: " << text;
}
} // namespace

TEST_F(DegenerateClouds, AHelixSucceeds)
{
  // The checks below accept a failure; this one shows that they see success too.
  const auto cloud = robust::toCloud(robust::scanOf(pcl::l1skeleton::synthetic::makeHelix(), 3000));
  const auto run = runChecked(cloud);
  EXPECT_TRUE(run.ok);
  EXPECT_GT(run.skeleton.edges.size(), 10u);
}

TEST_F(DegenerateClouds, NoInputCloud)
{
  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  robust::StderrCapture capture;
  const auto run = robust::runChecked(skel, 0);
  EXPECT_FALSE(run.ok);
  EXPECT_NE(capture.text().find("No input cloud"), std::string::npos);
}

TEST_F(DegenerateClouds, EmptyCloud)
{
  expectFailureExplained(Cloud::Ptr(new Cloud), "input cloud is empty");
  // The two-output overload clears its outputs as well.
  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  skel.setInputCloud(Cloud::Ptr(new Cloud));
  Cloud nodes;
  nodes.push_back(pcl::PointXYZ(1, 2, 3));
  std::vector<pcl::Vertices> edges(2);
  EXPECT_FALSE(skel.compute(nodes, edges));
  EXPECT_TRUE(nodes.empty());
  EXPECT_TRUE(edges.empty());
}

TEST_F(DegenerateClouds, OnePoint)
{
  expectFailureExplained(cloudOf({{1, 2, 3}}), "at least two finite points");
}

TEST_F(DegenerateClouds, TwoAndThreePoints)
{
  runChecked(cloudOf({{0, 0, 0}, {1, 0, 0}}));
  runChecked(cloudOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  runChecked(cloudOf({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}));
}

TEST_F(DegenerateClouds, AllPointsIdentical)
{
  Cloud::Ptr cloud(new Cloud);
  cloud->resize(5000, pcl::PointXYZ(3.5f, -1.0f, 2.0f));
  expectFailureExplained(cloud, "coincide");
}

TEST_F(DegenerateClouds, ThousandsOfDuplicatesOfAFewPoints)
{
  // Four corners of a tetrahedron, 1500 copies each: no neighbourhood has more than four
  // distinct positions.
  Cloud::Ptr corners(new Cloud);
  const pcl::PointXYZ c[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < 1500; ++k)
    for (const auto& p : c)
      corners->push_back(p);
  runChecked(corners);

  // Twelve points along a helix, 400 copies each, interleaved.
  // The cloud is held by name: a range-for over *toCloud(...) would iterate a cloud whose
  // only owner, the temporary pointer, is already gone (AddressSanitizer found it).
  const auto helix = robust::toCloud(robust::scanOf(pcl::l1skeleton::synthetic::makeHelix(), 12));
  Cloud::Ptr few(new Cloud);
  for (int k = 0; k < 400; ++k)
    for (const auto& p : *helix)
      few->push_back(p);
  runChecked(few);
}

TEST_F(DegenerateClouds, PointsOnALine)
{
  // Weighted medians and the repulsion of collinear points are on their line, and so must
  // be every node (the cross-sections have no extent for the ellipse fit).
  Cloud::Ptr line(new Cloud);
  for (int i = 0; i < 3000; ++i) {
    const float t = static_cast<float>(i) / 2999.0f;
    line->push_back(pcl::PointXYZ(2.0f * t, 1.0f - t, 0.5f));
  }
  const auto run = runChecked(line);
  for (const auto& p : run.skeleton.nodes) {
    // Distance to the line (2t, 1 - t, 0.5): the component of (x, y - 1) off (2, -1).
    const Eigen::Vector3d d(p.x, p.y - 1.0, p.z - 0.5);
    const Eigen::Vector3d u = Eigen::Vector3d(2.0, -1.0, 0.0).normalized();
    EXPECT_LT((d - d.dot(u) * u).norm(), 1e-4) << p;
  }
}

TEST_F(DegenerateClouds, AThinWireIsOnePathAlongItsAxis)
{
  // A tube 1000 times longer than thick: the automatic h0 (from the bounding box) is 35 tube
  // radii, so every sample is a branch point at once, the nodes stand far closer together
  // than the contact distance, and each node touches hundreds of others: nearly every
  // candidate edge has a short way round. The result must still be one path on the axis
  // (the run took 7.4 s before contacts were counted per node and short spanning-forest
  // paths spared the hole searches, 1.6 s after; time is measured, not tested, here).
  const double radius = 0.01;
  const Cloud::Ptr wire = robust::toCloud(robust::scanOf(robust::straightTube(10.0, radius), 20000));
  const auto run = runChecked(wire);
  ASSERT_TRUE(run.ok);
  EXPECT_EQ(run.skeleton.num_branches, 1);
  double lo = 10.0, hi = 0.0;
  for (const auto& p : run.skeleton.nodes) {
    EXPECT_LT(std::hypot(p.y, p.z), radius) << p;
    lo = std::min(lo, static_cast<double>(p.x));
    hi = std::max(hi, static_cast<double>(p.x));
  }
  EXPECT_GT(hi - lo, 9.0); // along the whole wire
}

TEST_F(DegenerateClouds, PointsOnAPlane)
{
  // A flat square sheet: no curve-like structure. Whatever is returned stays in the plane.
  Cloud::Ptr sheet(new Cloud);
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j)
      sheet->push_back(pcl::PointXYZ(i / 59.0f, j / 59.0f, 0.25f));
  const auto run = runChecked(sheet);
  for (const auto& p : run.skeleton.nodes)
    EXPECT_NEAR(p.z, 0.25f, 1e-4f) << p;
}

TEST_F(DegenerateClouds, NonFinitePointsAreIgnored)
{
  // Non-finite points are dropped before anything is drawn, so the skeleton is bit for bit
  // the one of the finite points alone, and the dropped points map to no node.
  const auto finite = robust::toCloud(robust::scanOf(pcl::l1skeleton::synthetic::makeY(), 3000));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const pcl::PointXYZ bad[] = {{nan, 0, 0}, {0, nan, 0}, {0, 0, nan}, {inf, 0, 0},
                               {0, -inf, 0}, {0, 0, inf}, {nan, nan, nan}, {-inf, inf, nan}};
  Cloud::Ptr mixed(new Cloud);
  std::vector<bool> is_bad;
  for (std::size_t j = 0; j < finite->size(); ++j) {
    if (j % 7 == 3) {
      mixed->push_back(bad[(j / 7) % 8]);
      is_bad.push_back(true);
    }
    mixed->push_back((*finite)[j]);
    is_bad.push_back(false);
  }
  const auto reference = runChecked(finite);
  const auto run = runChecked(mixed);
  ASSERT_TRUE(reference.ok);
  ASSERT_TRUE(run.ok);
  pcl::CurveSkeleton compacted = run.skeleton;
  compacted.point_to_node.clear();
  for (std::size_t j = 0; j < mixed->size(); ++j)
    if (is_bad[j])
      EXPECT_EQ(run.skeleton.point_to_node[j], -1) << "non-finite point " << j;
    else
      compacted.point_to_node.push_back(run.skeleton.point_to_node[j]);
  robust::expectIdentical(compacted, reference.skeleton);
}

TEST_F(DegenerateClouds, OnlyNonFinitePoints)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Cloud::Ptr cloud(new Cloud);
  for (int k = 0; k < 1000; ++k)
    cloud->push_back(k % 2 ? pcl::PointXYZ(nan, 1, 2) : pcl::PointXYZ(1, -inf, 2));
  expectFailureExplained(cloud, "no finite point");
}

TEST_F(DegenerateClouds, AlmostAllOutliers)
{
  pcl::l1skeleton::synthetic::Degradation d;
  d.outliers = 0.95;
  const auto points =
      pcl::l1skeleton::synthetic::makeScan(pcl::l1skeleton::synthetic::makeTorus(), 4000, d, 3);
  runChecked(robust::toCloud(points));
}

TEST_F(DegenerateClouds, OneFarAwayPoint)
{
  // One stray point at the edge of float range makes the bounding box huge: h0, the grid
  // cells and the density support all grow with it.
  auto cloud = robust::toCloud(robust::scanOf(pcl::l1skeleton::synthetic::makeHelix(), 3000));
  cloud->push_back(pcl::PointXYZ(3e38f, -3e38f, 3e38f));
  runChecked(cloud);
}
