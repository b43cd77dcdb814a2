/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <Eigen/Core>

#include <algorithm>

namespace pcl
{
namespace l1skeleton
{
/** \brief The closest point of segment [a, b] to p, as the parameter t in [0, 1] of
 *  a + t (b - a). A degenerate segment (a == b) gives t = 0.
 * \param[in] p the query point
 * \param[in] a, b the segment's end points
 * \param[out] t the parameter of the closest point
 * \return the squared distance from p to the segment */
inline double
pointSegmentSqrDistance(const Eigen::Vector3d& p,
                        const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b,
                        double& t)
{
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d - p).squaredNorm();
}

} // namespace l1skeleton
} // namespace pcl
