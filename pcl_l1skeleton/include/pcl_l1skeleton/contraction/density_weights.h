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
/** \brief Density weights of Section 4.3: for every input point q_j,
 *  d_j = 1 + sum_{j' != j} theta_hd(|q_j - q_j'|), theta_hd(r) = exp(-r^2 / (h_d/2)^2),
 *  and the returned weight is 1 / d_j, by which q_j's attraction is divided in Eq. (4).
 * \param[in] points the input points Q
 * \param[in] search radius search over the same points
 * \param[in] h_d the support radius of the density kernel (h0/2 by default)
 * \param[in] threads number of threads (0: all); the result does not depend on it
 * \return #Q weights in (0, 1] */
std::vector<double>
computeDensityWeights(const Points& points, const NeighborSearch& search, double h_d, int threads);

} // namespace l1skeleton
} // namespace pcl
