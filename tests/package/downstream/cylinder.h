/*
 * pcl_l1skeleton downstream check: a straight cylinder of points and what its skeleton must
 * satisfy, shared by the programs that run the algorithm.
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>

#include <pcl/point_cloud.h>

#include <cmath>
#include <cstddef>
#include <cstdio>

constexpr double kCylinderRadius = 0.1;
constexpr double kCylinderLength = 2.0;

/** \brief Points on the side of the cylinder of axis z, radius kCylinderRadius, z in
 *  [0, kCylinderLength]: its curve skeleton is the axis.
 * \param[out] cloud the points (replaced) */
template <typename PointT>
void
makeCylinder(pcl::PointCloud<PointT>& cloud)
{
  constexpr int rings = 100;
  constexpr int per_ring = 40;
  constexpr double two_pi = 6.283185307179586;
  cloud.clear();
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < per_ring; ++j) {
      // Alternate rings are rotated by half a step, as a scanner's rows would be.
      const double angle = two_pi * (j + 0.5 * (i % 2)) / per_ring;
      PointT p;
      p.x = static_cast<float>(kCylinderRadius * std::cos(angle));
      p.y = static_cast<float>(kCylinderRadius * std::sin(angle));
      p.z = static_cast<float>(kCylinderLength * i / (rings - 1));
      cloud.push_back(p);
    }
  }
}

/** \brief Check what any skeleton of the cylinder must satisfy: at least one node, every
 *  node inside the solid cylinder, consistent per-node vectors and edges, and one
 *  point_to_node entry per input point.
 * \param[in] skeleton the result of compute()
 * \param[in] input_size the number of input points
 * \return true when all hold; otherwise prints the first violation and returns false */
inline bool
checkCylinderSkeleton(const pcl::CurveSkeleton& skeleton, std::size_t input_size)
{
  const std::size_t n = skeleton.nodes.size();
  if (n == 0) {
    std::fprintf(stderr, "the skeleton of the cylinder is empty\n");
    return false;
  }
  const double tolerance = 1e-4; // float rounding of the input coordinates
  for (std::size_t i = 0; i < n; ++i) {
    const pcl::PointXYZ& p = skeleton.nodes[i];
    const double r = std::hypot(static_cast<double>(p.x), static_cast<double>(p.y));
    if (!(r <= kCylinderRadius + tolerance) || !(p.z >= -tolerance) ||
        !(p.z <= kCylinderLength + tolerance)) {
      std::fprintf(stderr, "node %zu (%g, %g, %g) is outside the cylinder\n", i, p.x, p.y, p.z);
      return false;
    }
  }
  if (skeleton.node_branch.size() != n || skeleton.node_type.size() != n ||
      skeleton.node_radius.size() != n) {
    std::fprintf(stderr, "per-node vectors do not have %zu entries\n", n);
    return false;
  }
  // The index type of pcl::Vertices is signed or not depending on the PCL version.
  const auto valid = [n](auto index) {
    return static_cast<long long>(index) >= 0 && static_cast<unsigned long long>(index) < n;
  };
  for (const pcl::Vertices& edge : skeleton.edges) {
    if (edge.vertices.size() != 2 || edge.vertices[0] == edge.vertices[1] ||
        !valid(edge.vertices[0]) || !valid(edge.vertices[1])) {
      std::fprintf(stderr, "an edge does not join two distinct nodes\n");
      return false;
    }
  }
  if (skeleton.point_to_node.size() != input_size) {
    std::fprintf(stderr, "point_to_node has %zu entries for %zu points\n",
                 skeleton.point_to_node.size(), input_size);
    return false;
  }
  return true;
}
