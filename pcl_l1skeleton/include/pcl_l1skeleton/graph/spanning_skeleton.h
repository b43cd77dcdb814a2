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
/** \brief The skeleton's edges from candidate connections between nodes: a minimum spanning
 *  forest (Boost.Graph's Kruskal, edge length as weight) gives the branches and junctions
 *  without knots; then a candidate left out is put back when it closes a cycle longer than
 *  loop_factor times the scale of its nodes — a hole of the shape (the torus, the cells
 *  of a ladder) rather than a knot of edges around a junction. Candidates are tried
 *  shortest first, so each hole is closed once, by its shortest edge.
 * \param[in] nodes node positions
 * \param[in] candidates candidate edges
 * \param[in] scale per node the size below which holes are not resolved (the larger of
 *  the local radius and half the neighbourhood radius h at which the node formed)
 * \param[in] loop_factor cycles shorter than loop_factor * scale are not holes
 * \return the chosen edges, normalised */
std::vector<Edge>
spanningSkeleton(const Points& nodes,
                 const std::vector<Edge>& candidates,
                 const std::vector<double>& scale,
                 double loop_factor);

/** \brief Length of the shortest path from a to b in the graph, or infinity when it is longer
 *  than bound. A Dijkstra search that stops once the bound is passed, so the cost stays local.
 * \param[in] nodes node positions
 * \param[in] adjacency sorted adjacency lists
 * \param[in] a start node
 * \param[in] b goal node
 * \param[in] bound the largest length of interest
 * \param[in] skip_direct ignore the edge a-b itself */
double
boundedPathLength(const Points& nodes,
                  const std::vector<std::vector<int>>& adjacency,
                  int a,
                  int b,
                  double bound,
                  bool skip_direct);

} // namespace l1skeleton
} // namespace pcl
