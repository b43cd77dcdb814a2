/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <string>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
/** \brief How a synthetic scan departs from a clean, complete, uniform sampling of the
 *  surface: the defects of raw scans that the L1-medial skeleton is meant to handle. */
struct Degradation
{
  /** \brief Standard deviation of the Gaussian noise added to each coordinate, as a fraction
   *  of the bounding-box diagonal of the shape (>= 0). */
  double noise = 0.0;
  /** \brief Fraction of the points that are outliers, uniform in the bounding box of the
   *  shape enlarged by 10% (in [0, 1]). */
  double outliers = 0.0;
  /** \brief 0: the whole surface; K > 0: only the points seen from K viewpoints outside the
   *  bounding box (facing one of them and not hidden by any tube). One view removes about
   *  half of the surface, two opposite views leave the silhouettes and hidden parts out. */
  int views = 0;
  /** \brief Strength of the density variation in [0, 1]: each surface point is kept with a
   *  probability that decreases exponentially along a random direction, by a factor 20^s
   *  from one side of the shape to the other (20 times at 1). */
  double nonuniform = 0.0;
};

/** \brief The largest number of views accepted by checkDegradation. */
constexpr int kMaxViews = 64;

/** \brief Check the ranges of the fields of a degradation.
 * \param[out] error the offending field and value, when false is returned
 * \return true when valid */
bool
checkDegradation(const Degradation& degradation, std::string& error);

/** \brief Named presets: clean (nothing), noise (noise 0.005), outliers (outliers 0.05),
 *  missing (1 view), nonuniform (nonuniform 1), all (all four together).
 * \param[in] name the preset name
 * \param[out] degradation the preset, when true is returned
 * \return false for an unknown name */
bool
degradationPreset(const std::string& name, Degradation& degradation);

/** \brief The names accepted by degradationPreset, in the order above. */
std::vector<std::string>
degradationPresetNames();

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
