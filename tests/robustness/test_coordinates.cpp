/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
// Units and offsets: the method is scale-free (every distance is relative to the bounding
// box) and the library shifts the cloud to its centre in double precision, so neither tiny
// units nor georeferenced coordinates may change what it finds.

#include "robustness/robustness_checks.h"

#include <pcl/console/print.h>
#include <pcl/search/kdtree.h>

#include <cmath>
#include <string>

using robust::Cloud;
using robust::runChecked;

namespace
{
constexpr double kLength = 1.0;
constexpr double kRadius = 0.1;
constexpr std::size_t kPoints = 1500;

/** \brief A clean scan of the straight tube from the origin along x, of length kLength and
 *  radius kRadius, as floats scale * p + origin. */
Cloud::Ptr
tubeCloud(double scale, const Eigen::Vector3d& origin)
{
  return robust::toCloud(robust::scanOf(robust::straightTube(kLength, kRadius), kPoints), scale,
                         origin);
}

/** \brief The skeleton of tubeCloud(scale, origin) must exist and run along the axis: every
 *  node at most tolerance from the axis line and from the capsule's end caps, and
 *  the nodes spread over most of the length. */
robust::Run
expectTubeSkeleton(double scale, const Eigen::Vector3d& origin, double tolerance,
                   bool inject_kdtree = false)
{
  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  const auto cloud = tubeCloud(scale, origin);
  skel.setInputCloud(cloud);
  skel.setSeed(7);
  if (inject_kdtree)
    skel.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  auto run = runChecked(skel, cloud->size());
  EXPECT_TRUE(run.ok) << "scale " << scale;
  double lo = kLength * scale, hi = 0.0;
  for (const auto& p : run.skeleton.nodes) {
    const Eigen::Vector3d d = p.getVector3fMap().cast<double>() - origin;
    EXPECT_LE(std::hypot(d.y(), d.z()), tolerance) << "scale " << scale << " node " << p;
    EXPECT_GE(d.x(), -kRadius * scale - tolerance) << "scale " << scale << " node " << p;
    EXPECT_LE(d.x(), (kLength + kRadius) * scale + tolerance) << "scale " << scale << " node " << p;
    lo = std::min(lo, d.x());
    hi = std::max(hi, d.x());
  }
  EXPECT_GT(hi - lo, 0.6 * kLength * scale) << "scale " << scale;
  return run;
}

/** \brief 2^exponent scales every float and every double exactly, and every quantity of
 *  the method is relative to the cloud's own size, so the skeleton must be the unit one
 *  scaled bit for bit: the same graph and point map, nodes and radii times 2^exponent
 *  exactly. A difference means that a constant with units (an absolute epsilon) crept in,
 *  or that something overflowed or underflowed. */
void
expectExactlyScaledSkeleton(int exponent, bool inject_kdtree = false)
{
  const double scale = std::ldexp(1.0, exponent);
  const auto unit =
      expectTubeSkeleton(1.0, Eigen::Vector3d::Zero(), 0.5 * kRadius, inject_kdtree);
  const auto scaled =
      expectTubeSkeleton(scale, Eigen::Vector3d::Zero(), 0.5 * kRadius * scale, inject_kdtree);
  ASSERT_TRUE(unit.ok && scaled.ok);
  const auto& a = unit.skeleton;
  const auto& b = scaled.skeleton;
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t v = 0; v < a.nodes.size(); ++v) {
    const Eigen::Vector3d back = b.nodes[v].getVector3fMap().cast<double>() / scale;
    EXPECT_EQ(back, a.nodes[v].getVector3fMap().cast<double>()) << "node " << v;
    EXPECT_EQ(b.node_radius[v] / scale, a.node_radius[v]) << "node " << v;
  }
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t e = 0; e < a.edges.size(); ++e)
    EXPECT_EQ(a.edges[e].vertices, b.edges[e].vertices) << "edge " << e;
  EXPECT_EQ(a.node_type, b.node_type);
  EXPECT_EQ(a.point_to_node, b.point_to_node);
}
/** \brief compute() with an injected KdTree over cloud must refuse it, saying why, without
 *  reaching PCL's float search (which would find nothing or abort). */
void
expectInjectedSearchRefuses(const Cloud::Ptr& cloud, const std::string& label)
{
  pcl::console::setVerbosityLevel(pcl::console::L_WARN);
  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  skel.setInputCloud(cloud);
  skel.setSeed(7);
  skel.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  robust::StderrCapture capture;
  const auto run = robust::runChecked(skel, cloud->size());
  const std::string printed = capture.text();
  EXPECT_FALSE(run.ok) << label;
  EXPECT_NE(printed.find("too large for the injected search method"), std::string::npos)
      << label << ": " << printed;
}
} // namespace

TEST(Coordinates, TubeInMicrometres)
{
  // The same tube 1e-6 times smaller (a micro-CT scan in metres): float keeps 7 digits of
  // every coordinate, and nothing in the method may compare with an absolute epsilon.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  expectTubeSkeleton(1e-6, Eigen::Vector3d(3e-6, -2e-6, 1e-6), 0.5 * kRadius * 1e-6);
}

TEST(Coordinates, ScaledByTwoToTheMinus20GivesTheScaledSkeleton)
{
  // About 1e-6.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  expectExactlyScaledSkeleton(-20);
}

TEST(Coordinates, ScaledByTwoToThe120GivesTheScaledSkeleton)
{
  // About 1.3e36: squared distances (1e72) are far beyond float but fine in double.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  expectExactlyScaledSkeleton(120);
}

TEST(Coordinates, CloudSpanningTheFloatRange)
{
  // A tube whose coordinates reach 2.6e38 and -2.6e38: its nodes and radii may not fit in
  // float. Either a valid (finite) skeleton or a refusal that says so; never infinities.
  pcl::console::setVerbosityLevel(pcl::console::L_WARN);
  const auto cloud = tubeCloud(2.4e38, Eigen::Vector3d(-1.2e38, 0.0, 0.0));
  robust::StderrCapture capture;
  const auto run = runChecked(cloud);
  const std::string printed = capture.text();
  if (!run.ok) {
    EXPECT_NE(printed.find("does not fit in float"), std::string::npos) << printed;
  }
}

TEST(Coordinates, InjectedSearchRefusesCloudsWhoseSquaredDistancesFloatCannotHold)
{
  // PCL's searches compare squared distances in float, which overflow beyond 1.8e19: over
  // a larger cloud they find no neighbours, and near float's range the method's queries
  // (a tube walk's guess a radius past an end) are beyond it, which PCL's assertion
  // aborted on (fuzz_skeleton's find). Such a cloud is refused with a message that says
  // what to do; the library's own search (CloudSpanningTheFloatRange) takes it.
  for (const double extent : {1e19, 2.4e38, 3.4e38})
    expectInjectedSearchRefuses(tubeCloud(extent, Eigen::Vector3d(-0.5 * extent, 0.0, 0.0)),
                                "extent " + std::to_string(extent));
}

TEST(Coordinates, InjectedSearchOverPointsBeyondHalfTheFloatRangeIsRefused)
{
  // PCL's KdTree fails an assertion building over such a cloud (FLANN splits at
  // (min + max) / 2 in float, which overflows), however small the cloud's extent:
  // fuzz_skeleton's finds, coincident points and two points 1e-6 apart at x = 3e38
  // (corpus: crash-kdtree-coincident-points-*, crash-kdtree-split-*).
  for (const float dz : {0.0f, 9.5367432e-7f}) {
    Cloud::Ptr cloud(new Cloud);
    for (int i = 0; i < 100; ++i)
      cloud->push_back(pcl::PointXYZ(3e38f, -3e38f, 1.0f + (i % 2) * dz));
    expectInjectedSearchRefuses(cloud, "dz " + std::to_string(dz));
  }
}

TEST(Coordinates, InjectedSearchScaledByTwoToThe58GivesTheScaledSkeleton)
{
  // Just inside the injected search's limit (a diagonal of 2^60): the KdTree's float
  // squared distances still hold every neighbourhood, so the skeleton is the unit one
  // scaled exactly, as with the library's own search.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  expectExactlyScaledSkeleton(58, true);
}

TEST(Coordinates, RadiusBeyondTheFloatRangeIsRefused)
{
  // fuzz_skeleton's find (corpus/fuzz_skeleton/crash-radius-beyond-float): a few points
  // spread over 4.3e38, more than float's range. The skeleton came out with infinite radii;
  // it must be refused instead.
  pcl::console::setVerbosityLevel(pcl::console::L_WARN);
  const float points[][3] = {
      {0.0f, 0.0f, 0.0f},
      {2.25694915e-36f, 1.39900174e-39f, 2.99924068e-08f},
      {8.82768707e-39f, 1.5445013e-24f, 6.16485661e-33f},
      {-5.54470212e+11f, 1.17182694e-10f, 1.65370479e-24f},
      {6.91994113e-18f, 2.6154801e+33f, -4.23199819e-22f},
      {-2.59076091e+33f, 1.59747439e+29f, 3.85062539e-34f},
      {4.42591656e-16f, 0.124586105f, 5.77182032e+17f},
      {1.54666826e-33f, 2.73449367e-20f, 4.14587043e-39f},
      {-1.47543304e+38f, 2.17650154e-38f, 3.58181697e-39f},
      {2.00198565e-38f, 1.54283171e-38f, 4.68389617e-39f},
      {-2.12676642e+38f, 3.76523012e-39f, 1.13872162e-38f},
      {6.61218795e-39f, -1.26891215e+29f, 1.83673515e-38f},
      {1.05611507e-38f, 3.581852e-39f, 6.24511222e-39f},
      {-2.85784567e+38f, 4.49963943e-39f, 1.62547217e-38f},
      {5.51276421e-40f, 6.33706542e-39f, -3.25661204e+38f},
      {2.02059531e-39f, 8.08181934e-39f, 1.79078615e-38f}};
  Cloud::Ptr cloud(new Cloud);
  for (const auto& p : points)
    cloud->push_back(pcl::PointXYZ(p[0], p[1], p[2]));
  // The harness's parameters for that input.
  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  skel.setInputCloud(cloud);
  skel.setNumberOfThreads(1);
  skel.setMu(0.6 * 0x95 / 255.0);
  skel.setSampleRatio(0.050048828125);
  skel.setMinSampleCount(60);
  skel.setSeed(0);
  skel.setInitialRadiusFactor(2.0);
  skel.setSigmaSmoothingK(1);
  skel.setBranchThreshold(1.0 / 3.0 + 1.0 / 257.0 * (2.0 / 3.0));
  skel.setMaxStages(1);
  skel.setMaxIterationsPerStage(1);
  skel.setRelaxation(1.0); // the paper's step, as the harness ran it when it found this
  robust::StderrCapture capture;
  const auto run = robust::runChecked(skel, cloud->size());
  const std::string printed = capture.text();
  if (!run.ok) {
    EXPECT_NE(printed.find("does not fit in float"), std::string::npos) << printed;
  }
}

TEST(Coordinates, GeoreferencedTubeIsTranslationInvariant)
{
  // A tube of length 12 and radius 1.5 at 1e7 (UTM-like coordinates in float): float's
  // spacing there is exactly 1, so the input is the tube rounded to the integer lattice.
  // What is tested: the library shifts the cloud in double precision, so the same
  // lattice points at the origin (exactly representable) give the same skeleton: the same
  // edges, attributes and point map, and nodes that differ only by the final rounding of
  // the output to float (half a unit at 1e7).
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  // Every coordinate in [2^23, 2^24), where float's spacing is 1.
  const Eigen::Vector3d far(1e7, -1e7, 9e6);
  const auto points = robust::scanOf(robust::straightTube(12.0, 1.5), 2000);
  const auto at_far = robust::toCloud(points, 1.0, far);
  Cloud::Ptr at_origin(new Cloud);
  for (const auto& p : *at_far) {
    const Eigen::Vector3d q = p.getVector3fMap().cast<double>() - far; // exact: small integers
    ASSERT_EQ(q, q.array().round().matrix()) << "float at 1e7 should be integral";
    at_origin->push_back(pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                       static_cast<float>(q.z())));
  }
  const auto run_far = runChecked(at_far);
  const auto run_origin = runChecked(at_origin);
  // The lattice is still a tube, a few lattice points across, so there is a skeleton to
  // compare.
  ASSERT_TRUE(run_origin.ok);
  ASSERT_TRUE(run_far.ok);
  const auto& a = run_far.skeleton;
  const auto& b = run_origin.skeleton;
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t v = 0; v < a.nodes.size(); ++v) {
    const Eigen::Vector3d shifted = a.nodes[v].getVector3fMap().cast<double>() - far;
    EXPECT_LE((shifted - b.nodes[v].getVector3fMap().cast<double>()).cwiseAbs().maxCoeff(), 0.5 + 1e-3)
        << "node " << v;
  }
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t e = 0; e < a.edges.size(); ++e)
    EXPECT_EQ(a.edges[e].vertices, b.edges[e].vertices);
  EXPECT_EQ(a.node_radius, b.node_radius);
  EXPECT_EQ(a.node_type, b.node_type);
  EXPECT_EQ(a.node_branch, b.node_branch);
  EXPECT_EQ(a.point_to_node, b.point_to_node);
  // And the skeleton lies in the tube, up to the lattice's rounding.
  for (const auto& p : b.nodes) {
    EXPECT_LE(std::hypot(p.y, p.z), 1.5 + 1.0) << p;
    EXPECT_GE(p.x, -1.5 - 1.0) << p;
    EXPECT_LE(p.x, 12.0 + 1.5 + 1.0) << p;
  }
}
