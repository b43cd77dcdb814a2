/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/common/union_find.h>
#include <pcl_l1skeleton/curve_skeleton.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Degree of every node. */
std::vector<int>
nodeDegrees(const Graph& graph);

/** \brief Adjacency lists, each sorted. */
std::vector<std::vector<int>>
adjacency(const Graph& graph);

/** \brief Connected components (Boost.Graph).
 * \param[out] component per node its component id, ids from 0 in order of first node
 * \return the number of components (0 for an empty graph) */
int
connectedComponents(const Graph& graph, std::vector<int>& component);

/** \brief Independent loops (cycle rank) E - V + C. */
int
independentLoops(const Graph& graph);

/** \brief The graph's branches: maximal chains of degree-2 nodes between nodes of other
 *  degree (each chain lists its two end nodes too), and closed loops of degree-2 nodes
 *  (listed once, without repeating the first node; closed[k] is true). */
struct BranchChains
{
  std::vector<std::vector<int>> chains;
  std::vector<char> closed;
};

/** \brief Split the graph into its branches. Deterministic: chains start from the lowest
 *  node index and follow the lowest neighbour first. */
BranchChains
decomposeBranches(const Graph& graph);

/** \brief Node types from degrees, and the branch of every node (-1 for junctions and
 *  isolated nodes) from decomposeBranches.
 * \return the number of branches */
int
classifyNodes(const Graph& graph, std::vector<SkeletonNodeType>& type, std::vector<int>& branch);

/** \brief Sort each edge as (min, max), drop self-loops and duplicates, sort the list. */
void
normalizeEdges(Graph& graph);

/** \brief Keep the nodes with keep[i] true and the edges between them.
 * \param[out] old_to_new per old node its new index, -1 when dropped (optional) */
Graph
keepNodes(const Graph& graph, const std::vector<char>& keep, std::vector<int>* old_to_new = nullptr);

} // namespace l1skeleton
} // namespace pcl
