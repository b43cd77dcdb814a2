/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/recentering/recentering.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Re-center every branch of a skeleton (Section 4.4): each node inside a branch
 *  (degree 2) moves to the centre of the ellipse fitted to the input points near its normal
 *  plane, when the fit is accepted; then each branch is smoothed once more with its
 *  junctions and ends fixed. Junctions and ends keep their position: their normal plane is
 *  not defined by one branch.
 * \param[in,out] graph the skeleton (positions change, topology does not)
 * \param[in,out] radius per node thickness: replaced by sqrt(a b) of accepted fits
 * \param[in] points input points
 * \param[in] search radius search over points
 * \param[in] min_scale the smallest local scale of a fit (h0)
 * \param[in] options the fitting options (ratios of the local scale)
 * \param[in] threads number of threads (0: all); the result does not depend on it
 * \return the number of nodes moved */
int
recenterSkeleton(Graph& graph,
                 std::vector<double>& radius,
                 const Points& points,
                 const NeighborSearch& search,
                 double min_scale,
                 const RecenteringOptions& options,
                 int threads);

} // namespace l1skeleton
} // namespace pcl
