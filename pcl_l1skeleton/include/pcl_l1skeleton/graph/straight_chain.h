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
/** \brief The inner nodes of a straight chain of segments edges from node from, at pa with
 *  radius ra, towards pb with radius rb: segments - 1 new nodes at pa + k / segments (pb -
 *  pa), k = 1 .. segments - 1, with the radius interpolated the same way, appended to graph
 *  and radius in that order and linked from from one by one. The caller links the returned
 *  node to the chain's far end (an existing node at pb, or one it adds there), so that a
 *  join of two nodes and a new tube share one layout (joinFacingPieces,
 *  recoverUncoveredTubes), with nodes about as far apart as the resampled branches'.
 * \param[in,out] graph the skeleton: nodes and edges are appended
 * \param[in,out] radius per node its radius (parallel to graph.nodes)
 * \param[in] from the node the chain starts from
 * \param[in] pa, pb the chain's ends, by value: they may be nodes of graph, whose storage
 *  the new nodes reallocate
 * \param[in] segments the chain's edges, including the last one (left to the caller); 1 or
 *  fewer: no inner node
 * \return the last inner node, or from when there is none */
int
layChainInnerNodes(Graph& graph,
                   std::vector<double>& radius,
                   int from,
                   Eigen::Vector3d pa,
                   double ra,
                   Eigen::Vector3d pb,
                   double rb,
                   int segments);

} // namespace l1skeleton
} // namespace pcl
