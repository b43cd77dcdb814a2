/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/graph/graph_cleanup.h>
#include <pcl_l1skeleton/graph/inside_test.h>

namespace pcl
{
namespace l1skeleton
{
/** \brief Put each junction where its branches meet.
 *
 * The L1-median of a neighbourhood that holds a junction lies inside the corner the branches
 * make, so contracted branches stop short of the junction and round it off (a cube corner is
 * cut by about h). For every junction, a line is fitted to each incident branch beyond that
 * rounded part (from h/2 to 2h along it, the outer half of a shorter branch); the junction moves to the point nearest to all
 * the lines (least squares, held near its old place for lines that are nearly parallel, as
 * the two halves of a rod at a T), when that point is within h and inside the shape, and the
 * rounded part of each branch is replaced by a straight edge to it.
 *
 * Branches that leave side by side (their lines within 45 degrees of each other, as legs
 * from a pelvis) pass by the junction rather than through it: each of them whose line
 * lies more than a radius from the junction leaves it square to that line instead,
 * through an elbow at the junction's foot on the line (the last node of its rounded part,
 * moved there), when both legs of the elbow stay inside the shape. A straight edge would
 * cut through the crotch, outside both legs. The elbow only changes how a branch reaches a
 * junction that moves anyway: one whose straight edges leave the shape stays where it was.
 * \param[in,out] graph the skeleton (nodes of the rounded parts lose their edges)
 * \param[in] scales per node radius and h
 * \param[in] inside the test that new edges stay in the shape
 * \return the number of junctions moved */
int
refineJunctions(Graph& graph, const NodeScales& scales, const InsideTest& inside);

/** \brief Extend free ends to the tip of the shape: contracted branches stop about a radius
 *  or more short of a free end (the L1-median of a neighbourhood at a tip lies behind it).
 *  An end moves along its branch direction to where the input points ahead of it, within
 *  1.5 local radii of the branch line and h of the end, end without a gap (a quarter radius),
 *  less one radius (the cap).
 * \param[in,out] graph the skeleton
 * \param[in] scales per node radius and h
 * \param[in] points input points
 * \param[in] search radius search over points
 * \return the number of ends moved */
int
extendTips(Graph& graph, const NodeScales& scales, const Points& points, const NeighborSearch& search);

} // namespace l1skeleton
} // namespace pcl
