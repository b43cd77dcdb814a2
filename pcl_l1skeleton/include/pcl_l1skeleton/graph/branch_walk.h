/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>

#include <limits>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief The nodes of one branch of a skeleton graph, walked from a node along one edge. */
struct BranchWalk
{
  std::vector<int> nodes;        //!< the nodes after the start, in walking order
  std::vector<double> arc;       //!< arc length from the start to each of them
  bool reached_junction = false; //!< the walk stopped at a node of degree 3 or more
};

/** \brief Walk a branch from start through its neighbour first, on through nodes of degree
 *  2, up to and including the first node that is not of degree 2 (a junction or another
 *  end), the first node at an arc length of max_arc or more, or start itself (a closed
 *  loop), whichever comes first. Graph clean-up, junction refinement and tip extension all
 *  read a branch near one of its nodes this way.
 * \param[in] graph the skeleton
 * \param[in] adjacency its adjacency lists (adjacency(graph))
 * \param[in] start the node to walk from (not part of the walk)
 * \param[in] first a neighbour of start: the edge to walk along
 * \param[in] max_arc how far to walk, along the branch */
BranchWalk
walkBranch(const Graph& graph,
           const std::vector<std::vector<int>>& adjacency,
           int start,
           int first,
           double max_arc = std::numeric_limits<double>::infinity());

} // namespace l1skeleton
} // namespace pcl
