/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/graph/inside_test.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Per-node scales that the clean-up rules are relative to. */
struct NodeScales
{
  std::vector<double> radius; //!< local radius of the shape at the node (InsideTest)
  std::vector<double> h;      //!< neighbourhood radius at which the node was frozen
};

/** \brief Connect free ends that stopped short of the rest of the skeleton (Section 4.2:
 *  bridges that found no partner, joints the bridges did not make, loops to close).
 *  Ends that face each other within reach (max(h, 2 radius)) meet: two are joined
 *  directly, three or more at a new junction node placed where their rays meet (its scales
 *  appended to scales). A remaining end links to the nearest node ahead of it (angle to
 *  its outward direction below 90 degrees) within reach, never to its own tip. Every new
 *  edge must stay inside the shape.
 * \return the number of edges added */
int
joinDanglingEnds(Graph& graph, NodeScales& scales, const InsideTest& inside);

/** \brief Remove every edge longer than the local radius that leaves the shape.
 * \return the number of edges removed */
int
removeVoidEdges(Graph& graph, const NodeScales& scales, const InsideTest& inside);

/** \brief Break cycles shorter than factor times the local radius (they are knots of
 *  edges around a junction, not holes of the shape): the longest edge of such a cycle goes.
 * \return the number of edges removed */
int
removeShortCycles(Graph& graph, const NodeScales& scales, double factor);

/** \brief Remove spurs: branches from a junction to a free end shorter than factor times
 *  the junction's local radius, or than half the radius h at which its tip formed
 *  (bumps of the surface, not limbs).
 * \return the number of spurs removed */
int
pruneShortSpurs(Graph& graph, const NodeScales& scales, double factor);

/** \brief Merge junctions joined by a branch shorter than their local radius into one
 *  junction at their mean. The absorbed nodes are left without edges.
 * \return the number of merges */
int
mergeCloseJunctions(Graph& graph, const NodeScales& scales);

/** \brief Join separate components by their shortest gaps (Kruskal over node pairs closer
 *  than twice the larger h), where the joining edge stays inside the shape.
 * \return the number of edges added */
int
connectComponents(Graph& graph, const NodeScales& scales, const InsideTest& inside);

/** \brief Drop components with fewer than min_nodes nodes, unless it is the only one.
 * \return the number of components dropped */
int
dropSmallComponents(Graph& graph, int min_nodes);

} // namespace l1skeleton
} // namespace pcl
