/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
// Units and offsets: the method is scale-free (every distance is relative to the bounding
// box) and the library shifts the cloud to its centre in double precision, so neither tiny
// units nor georeferenced coordinates may change what it finds.

#include "robustness/robustness_checks.h"

#include <pcl/console/print.h>

#include <cmath>

using robust::Cloud;
using robust::runChecked;

namespace
{
constexpr double kLength = 1.0;
constexpr double kRadius = 0.1;
constexpr std::size_t kPoints = 2000;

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
expectTubeSkeleton(double scale, const Eigen::Vector3d& origin, double tolerance)
{
  auto run = runChecked(tubeCloud(scale, origin));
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
} // namespace

TEST(Coordinates, TubeInMicrometres)
{
  // The same tube 1e-6 times smaller (a micro-CT scan in metres): float keeps 7 digits of
  // every coordinate, and nothing in the method may compare with an absolute epsilon.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  expectTubeSkeleton(1e-6, Eigen::Vector3d(3e-6, -2e-6, 1e-6), 0.5 * kRadius * 1e-6);
}

TEST(Coordinates, ScaledByAPowerOfTwoGivesTheScaledSkeleton)
{
  // 2^-20 (about 1e-6) scales every float and every double exactly, and every quantity of
  // the method is relative to the cloud's own size, so the skeleton is the unit one scaled
  // bit for bit: the same graph and point map, nodes and radii times 2^-20 exactly. A
  // difference means that a constant with units (an absolute epsilon) crept in.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  const double scale = std::ldexp(1.0, -20);
  const auto unit = expectTubeSkeleton(1.0, Eigen::Vector3d::Zero(), 0.5 * kRadius);
  const auto tiny = expectTubeSkeleton(scale, Eigen::Vector3d::Zero(), 0.5 * kRadius * scale);
  ASSERT_TRUE(unit.ok && tiny.ok);
  const auto& a = unit.skeleton;
  const auto& b = tiny.skeleton;
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t v = 0; v < a.nodes.size(); ++v) {
    const Eigen::Vector3d grown = b.nodes[v].getVector3fMap().cast<double>() / scale;
    EXPECT_EQ(grown, a.nodes[v].getVector3fMap().cast<double>()) << "node " << v;
    EXPECT_EQ(b.node_radius[v] / scale, a.node_radius[v]) << "node " << v;
  }
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t e = 0; e < a.edges.size(); ++e)
    EXPECT_EQ(a.edges[e].vertices, b.edges[e].vertices) << "edge " << e;
  EXPECT_EQ(a.node_type, b.node_type);
  EXPECT_EQ(a.point_to_node, b.point_to_node);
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
