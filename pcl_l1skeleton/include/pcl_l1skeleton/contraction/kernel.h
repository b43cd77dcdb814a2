/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace l1skeleton
{
/** \brief theta(r) = exp(-r^2 / (h/2)^2), the weight function of Eq. (1), from r^2.
 *  Its support radius is h: theta(h) = exp(-4) and every neighbourhood query uses radius h. */
inline double
theta(double sqr_distance, double h)
{
  return std::exp(-4.0 * sqr_distance / (h * h));
}

/** \brief Distances below this fraction of h are clamped in the 1/r and 1/r^2 terms of Eq. (4),
 *  so that a sample landing on an input point (or on another sample) gets a large but finite
 *  weight instead of a division by zero. */
constexpr double kMinDistanceRatio = 1e-4;

/** \brief max(r, kMinDistanceRatio * h) from r^2: the guarded distance of the 1/r terms. */
inline double
guardedDistance(double sqr_distance, double h)
{
  return std::max(std::sqrt(sqr_distance), kMinDistanceRatio * h);
}

} // namespace l1skeleton
} // namespace pcl
