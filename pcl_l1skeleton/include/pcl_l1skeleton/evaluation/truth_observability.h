/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
/** \brief When a stretch of the true centerline counts as seen by the scan. */
struct ObservabilityOptions
{
  /** \brief A centerline point is seen when at least min_points input points lie within
   *  radius_factor times the local radius of the truth there (finite, > 0). With 1.5 the
   *  ball holds the ring of the tube's surface around that point, from any side seen. */
  double radius_factor = 1.5;
  /** \brief Fewest points that see a centerline point (>= 1): more than a stray outlier. */
  int min_points = 3;
  /** \brief Edges are sampled every sample_spacing_ratio times the smaller radius of their
   *  two ends (finite, > 0); never finer than a million samples in all. */
  double sample_spacing_ratio = 0.25;
};

/** \brief Fraction of the true centerline length that the scan has no data at.
 *
 * A tube that no viewpoint of a scan saw (an arm of a star hidden behind the others) has
 * no input point around its centerline, and no skeleton made from the data can cover it:
 * the coverage of a skeleton that stays within the data is at most about 1 minus this
 * fraction. The report prints it beside the coverage so that such a case can be told from
 * a failure of the method. Length-weighted over samples along every truth edge, each
 * tested with the local radius interpolated between the edge's ends.
 * \param[in] truth the true centerline graph, with node_radius (curve_skeleton.h)
 * \param[in] cloud the scan (non-finite points ignored)
 * \param[in] options what counts as seen; invalid values give NaN
 * \return the fraction in [0, 1]; 0 for a truth without length, NaN for invalid options */
double
unseenFraction(const CurveSkeleton& truth,
               const pcl::PointCloud<pcl::PointXYZ>& cloud,
               const ObservabilityOptions& options = ObservabilityOptions());

} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
