/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>

#include <functional>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief The skeleton's edges from candidate connections between nodes: a minimum spanning
 *  forest (Kruskal's, edge length as weight, ties in the order of the normalised
 *  candidates) gives the branches and junctions without knots; then a candidate left out
 *  is put back when it closes a cycle longer than loop_factor times the scale of its nodes,
 *  and more than 4 times the edge itself — a hole of the shape (the torus, the cells of a
 *  ladder), which tracing leaves open by a short gap, rather than a knot of edges around a
 *  junction, which a long chord closes (a third or more of its cycle). Candidates are tried
 *  shortest first, so each hole is closed once, by its shortest edge.
 *
 *  An edge that closes a hole must also stay inside the shape (segment_inside), unless it
 *  continues a free end of the forest (continuesFreeEnd over the end's scale): a ring
 *  whose scan has a gap is traced into an arc whose ends face each other across the gap,
 *  whereas a contact between two coils of a helix, or across the void between two arms,
 *  leaves the side of a branch and crosses empty space. Without the rule, outliers and
 *  holes in the data closed such contacts into false loops.
 * \param[in] nodes node positions
 * \param[in] candidates candidate edges
 * \param[in] scale per node the size below which holes are not resolved (the larger of
 *  the local radius and half the neighbourhood radius h at which the node formed)
 * \param[in] loop_factor cycles shorter than loop_factor * scale are not holes
 * \param[in] segment_inside whether the segment between two nodes stays inside the shape
 *  (InsideTest::segmentInside); when empty, every hole edge is taken
 * \return the chosen edges, normalised */
std::vector<Edge>
spanningSkeleton(const Points& nodes,
                 const std::vector<Edge>& candidates,
                 const std::vector<double>& scale,
                 double loop_factor,
                 const std::function<bool(int, int)>& segment_inside = {});

/** \brief Whether a new edge between a and b would close a hole of the shape rather than a
 *  knot: the graph's shortest path between them is longer than loop_factor times the
 *  larger of their scales, and more than 4 times the edge itself (the rule of
 *  spanningSkeleton, which joinFacingEnds shares). False when the path is short; true
 *  when there is none.
 * \param[in] nodes node positions
 * \param[in] adjacency adjacency lists of the graph without the new edge
 * \param[in] a one end of the new edge
 * \param[in] b the other end
 * \param[in] scale_a scale of a (max(radius, h/2))
 * \param[in] scale_b scale of b
 * \param[in] loop_factor cycles shorter than loop_factor * scale are not holes */
bool
closesHole(const Points& nodes,
           const std::vector<std::vector<int>>& adjacency,
           int a,
           int b,
           double scale_a,
           double scale_b,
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
