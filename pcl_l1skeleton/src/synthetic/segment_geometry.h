/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

// Internal: point-to-tube geometry shared by the distance queries and the union of tubes.

#include <Eigen/Core>

#include <algorithm>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace detail
{
/** \brief Parameter in [0, 1] of the point of segment [a, b] closest to p (0 when a == b). */
inline double
closestParameter(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p)
{
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  if (!(l2 > 0.0))
    return 0.0;
  return std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
}

/** \brief Distance from p to the segment [a, b] and radius interpolated at the closest point. */
inline double
distanceToTubeAxis(const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b,
                   double ra,
                   double rb,
                   const Eigen::Vector3d& p,
                   double& radius)
{
  const double t = closestParameter(a, b, p);
  radius = ra + t * (rb - ra);
  return (a + t * (b - a) - p).norm();
}

/** \brief Clearance of p to one tube: distance to its axis minus the radius there. */
inline double
tubeClearance(const Eigen::Vector3d& a,
              const Eigen::Vector3d& b,
              double ra,
              double rb,
              const Eigen::Vector3d& p)
{
  double radius;
  const double d = distanceToTubeAxis(a, b, ra, rb, p, radius);
  return d - radius;
}

} // namespace detail
} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
