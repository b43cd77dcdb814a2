/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/synthetic/centerline.h>
#include <pcl_l1skeleton/synthetic/degradation.h>
#include <pcl_l1skeleton/synthetic/tube_union.h>

#include <cstdint>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
/** \brief A synthetic raw scan of the union of tubes of a centerline: exactly n points.
 *
 * Surface points are drawn uniformly by area (sampleTubeSurface) and, when the degradation
 * asks for it, kept only when visible from a viewpoint (views) and with the probability of
 * the density variation (nonuniform), until n - round(outliers * n) are kept; each then
 * moves by Gaussian noise; the outliers are added; the points are shuffled. Each step draws
 * from its own random stream, so, for the same seed, a scan with noise is the clean scan with
 * every point displaced, and a scan with views keeps a subset of the clean candidates.
 * \param[in] centerline the centerline (must pass checkCenterline)
 * \param[in] n the number of points
 * \param[in] degradation the defects (must pass checkDegradation)
 * \param[in] seed the seed (the same seed gives the same scan on every platform, up to the
 *  last bit of std::log in the noise)
 * \return the points; empty for an invalid centerline or degradation */
Points
makeScan(const Centerline& centerline,
         std::size_t n,
         const Degradation& degradation,
         std::uint64_t seed);

/** \brief The viewpoints used by makeScan for views > 0: at one bounding-box diagonal from
 *  the centre of the box, 30 degrees above (even views) or below (odd views) its horizontal
 *  plane, at azimuths evenly spread from a random start, so two views are opposite.
 * \param[in] centerline the centerline
 * \param[in] views number of viewpoints (<= 0 gives none)
 * \param[in] seed the seed of the scan */
std::vector<Eigen::Vector3d>
scanViewpoints(const Centerline& centerline, int views, std::uint64_t seed);

/** \brief Whether a surface point is seen from a viewpoint: its normal faces the viewpoint
 *  and the segment between them passes through no tube.
 * \param[in] tubes the union of tubes
 * \param[in] point a point on the surface of the union
 * \param[in] normal its outward normal
 * \param[in] viewpoint the viewpoint */
bool
isVisible(const TubeUnion& tubes,
          const Eigen::Vector3d& point,
          const Eigen::Vector3d& normal,
          const Eigen::Vector3d& viewpoint);

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
