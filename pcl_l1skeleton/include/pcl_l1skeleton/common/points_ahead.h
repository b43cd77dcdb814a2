/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief How far the input reaches ahead of a skeleton tip: the positions t along the unit
 *  direction d of the points q with t = (q - origin).d > 0 and a distance of at most
 *  tube_radius from the ray origin + t d, among the points within search_radius of origin.
 *  Tip extension and tip alignment both bound a free end by the data of its tube this way.
 * \param[in] points the input cloud
 * \param[in] search a search over points
 * \param[in] origin where the ray starts
 * \param[in] d its unit direction
 * \param[in] search_radius the ball around origin the points are taken from
 * \param[in] tube_radius the largest distance from the ray
 * \param[out] t the positions along d, in increasing order */
void
pointsAhead(const Points& points,
            const NeighborSearch& search,
            const Eigen::Vector3d& origin,
            const Eigen::Vector3d& d,
            double search_radius,
            double tube_radius,
            std::vector<double>& t);

} // namespace l1skeleton
} // namespace pcl
