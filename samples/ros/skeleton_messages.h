/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * ROS 1 messages of a curve skeleton, and the check of an input PointCloud2 before it is
 * converted.
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>

#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/Marker.h>

#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace ros1
{
/** \brief Sizes of the markers, in the units of the input. */
struct MarkerSizes
{
  /** \brief Width of the edge lines; 0 selects 0.5% of the diagonal of the nodes' box. */
  double line_width = 0.0;
  /** \brief Diameter of the junction spheres; 0 selects 3% of that diagonal. */
  double junction_size = 0.0;
};

/** \brief Check that a PointCloud2 can be read as pcl::PointXYZ without reading past its
 *  data: float32 fields x, y and z that fit in a point, and data, row_step and point_step
 *  that agree with width and height.
 * \param[in] msg the message
 * \param[out] error what is wrong, when false is returned
 * \return true when pcl::fromROSMsg into pcl::PointCloud<pcl::PointXYZ> is safe and exact */
bool
checkXYZCloud(const sensor_msgs::PointCloud2& msg, std::string& error);

/** \brief The nodes of a skeleton as an unorganized PointCloud2 (height 1, width #V, dense)
 *  with the fields x, y, z (float32), radius (float32), label (uint8, the SkeletonNodeType
 *  value) and branch (int32, -1 for junctions). Per-node vectors of the wrong size give
 *  radius 0, the label from the node degree and branch -1, as writeSkeleton does.
 * \param[in] skeleton the skeleton
 * \param[in] header frame and stamp of the message
 * \return the message */
sensor_msgs::PointCloud2
toNodeCloud(const CurveSkeleton& skeleton, const std_msgs::Header& header);

/** \brief The edges of a skeleton as a LINE_LIST marker: two points per edge, in the order
 *  of skeleton.edges (namespace "skeleton", id 0); an edge that does not join two existing
 *  nodes is left out.
 * \param[in] skeleton the skeleton
 * \param[in] header frame and stamp of the marker
 * \param[in] sizes the line width
 * \return the marker */
visualization_msgs::Marker
toEdgeMarker(const CurveSkeleton& skeleton,
             const std_msgs::Header& header,
             const MarkerSizes& sizes);

/** \brief The junctions of a skeleton (nodes of degree 3 or more, counted from the edges) as a
 *  SPHERE_LIST marker (namespace "skeleton", id 1), in node order; no point when the
 *  skeleton has no junction.
 * \param[in] skeleton the skeleton
 * \param[in] header frame and stamp of the marker
 * \param[in] sizes the sphere diameter
 * \return the marker */
visualization_msgs::Marker
toJunctionMarker(const CurveSkeleton& skeleton,
                 const std_msgs::Header& header,
                 const MarkerSizes& sizes);

} // namespace ros1
} // namespace l1skeleton
} // namespace pcl
