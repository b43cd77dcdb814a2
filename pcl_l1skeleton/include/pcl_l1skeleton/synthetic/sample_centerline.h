/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/synthetic/centerline.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
/** \brief Points along the centerline, at most spacing apart along every edge: every node
 *  once, then for each edge of length L its ceil(L / spacing) - 1 interior points at equal
 *  steps L / ceil(L / spacing). Used to measure how much of the true centerline a skeleton
 *  covers.
 * \param[in] centerline the centerline (edges with invalid indices are skipped)
 * \param[in] spacing the largest step along an edge (> 0 and finite)
 * \return the points; empty when spacing is not positive and finite */
std::vector<Eigen::Vector3d>
sampleCenterline(const Centerline& centerline, double spacing);

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
