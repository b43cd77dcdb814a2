/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * The parameters of the ROS 1 node, read from its private namespace.
 */
#pragma once

#include "skeleton_messages.h"

#include <pcl_l1skeleton/l1_medial_skeleton.h>

#include <ros/node_handle.h>

#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace ros1
{
/** \brief Read every parameter of pcl::L1MedialSkeleton from the parameter server and apply
 *  it; a parameter that is not set keeps the value the skeleton already has (its getter), so
 *  the class's defaults are the node's. Names are the setters' in snake case: mu,
 *  initial_radius, initial_radius_factor, radius_growth_ratio, min_relative_radius_growth,
 *  density_radius_ratio,
 *  sigma_smoothing_k, branch_threshold, tracing_cosine, min_branch_size, sample_count,
 *  sample_ratio, min_sample_count, max_iterations_per_stage, convergence_tolerance,
 *  relaxation, max_stages, density_weighting, recentering, attraction_weight ("l1_median" or
 *  "gaussian_mean"), seed (a non-negative integer) and threads.
 *  Then the node's own: line_width and junction_size (see MarkerSizes).
 * \param[in] nh the node handle whose namespace holds the parameters (the private one, "~")
 * \param[in,out] skeleton the skeleton to configure; unchanged when false is returned
 * \param[in,out] sizes the marker sizes; unchanged when false is returned
 * \param[out] error the first parameter that has the wrong type or an invalid value, named
 *  with its full name, when false is returned
 * \return true when every parameter that is set has the right type and all are valid */
bool
loadParameters(const ::ros::NodeHandle& nh,
               pcl::L1MedialSkeleton<pcl::PointXYZ>& skeleton,
               MarkerSizes& sizes,
               std::string& error);

} // namespace ros1
} // namespace l1skeleton
} // namespace pcl
