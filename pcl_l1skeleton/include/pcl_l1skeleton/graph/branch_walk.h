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

/** \brief The tube radius behind a free end: the median of the local radii of the walk's
 *  nodes of degree 2 within arc length reach of its start. The end's own radius sees only
 *  the cap, and a junction's sees the other tubes too, so neither is used. Tip extension and
 *  the tube walks both set their step by it.
 * \param[in] walk a walk from the end (walkBranch)
 * \param[in] adjacency the graph's adjacency lists
 * \param[in] radius local radius per node (NodeScales::radius)
 * \param[in] reach how far behind the end the nodes count, along the branch
 * \return the median, or 0 when no node of degree 2 lies within reach */
double
tubeRadiusBehindEnd(const BranchWalk& walk,
                    const std::vector<std::vector<int>>& adjacency,
                    const std::vector<double>& radius,
                    double reach = std::numeric_limits<double>::infinity());

} // namespace l1skeleton
} // namespace pcl
