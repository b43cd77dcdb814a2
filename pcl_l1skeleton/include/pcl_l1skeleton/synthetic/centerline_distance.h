/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/synthetic/centerline.h>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
/** \brief Exact Euclidean distance from p to the centerline (brute force over the edges).
 * \param[in] centerline the centerline (edges with invalid indices are skipped)
 * \param[in] p the query point
 * \param[out] local_radius when not null: the tube radius interpolated at the closest point
 *  of the centerline (0 when there is no edge)
 * \return the distance; +infinity when the centerline has no edge */
double
distanceToCenterline(const Centerline& centerline,
                     const Eigen::Vector3d& p,
                     double* local_radius = nullptr);

/** \brief Level-set function of the union of tubes (brute force over the edges): the minimum
 *  over the edges of (distance to the edge - radius at the closest point of that edge).
 *  Negative strictly inside the union, zero on its boundary, positive outside. It equals the
 *  distance to the surface near a tube of constant radius; near a cone or a junction of
 *  tubes of different radii it is a level-set value, not a Euclidean distance.
 * \return the value; +infinity when the centerline has no edge */
double
tubeClearance(const Centerline& centerline, const Eigen::Vector3d& p);

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
