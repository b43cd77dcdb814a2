/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Resample a polyline by arc length: the first and last points are kept and the
 *  points in between are placed every length / ceil(length / spacing), so that the spacing
 *  is at most the one asked for and the same along the whole polyline.
 * \param[in] polyline at least two points (closed: the last point is joined to the first)
 * \param[in] spacing the largest spacing wanted (> 0)
 * \param[in] closed whether the polyline is a loop
 * \return the resampled points (a closed loop keeps at least three) */
Points
resamplePolyline(const Points& polyline, double spacing, bool closed);

/** \brief Laplacian smoothing with weights (1/4, 1/2, 1/4), the end points fixed (for an
 *  open polyline), passes times. */
void
smoothPolyline(Points& polyline, bool closed, int passes);

/** \brief Down-sample and smooth every branch on its own (Section 4.2, "down-sampling and
 *  smoothing are applied to each branch independently"): junctions and ends keep their
 *  position and identity, the nodes between them are replaced by a resampled and smoothed
 *  polyline.
 * \param[in] graph the skeleton graph (normalised edges)
 * \param[in] spacing the node spacing wanted along branches
 * \param[in] passes smoothing passes
 * \param[out] source per new node the old node it was (junctions/ends) or -1 (new)
 * \return the new graph; nodes without edges are dropped */
Graph
resampleBranches(const Graph& graph, double spacing, int passes, std::vector<int>* source = nullptr);

} // namespace l1skeleton
} // namespace pcl
