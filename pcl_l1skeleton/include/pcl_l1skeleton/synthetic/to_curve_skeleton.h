/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/synthetic/centerline.h>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
/** \brief The centerline as a CurveSkeleton, to write the ground truth with the skeleton
 *  writers or to compare it with a computed skeleton: the nodes, the edges, node_radius =
 *  the tube radius, node_type from the degrees, the branches (maximal chains between
 *  junctions and ends; a loop without junction is one branch) with node_branch -1 at
 *  junctions. point_to_node is left empty (there is no input cloud).
 * \param[in] centerline the centerline (edges with invalid indices are dropped)
 * \return the skeleton */
CurveSkeleton
toCurveSkeleton(const Centerline& centerline);

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
