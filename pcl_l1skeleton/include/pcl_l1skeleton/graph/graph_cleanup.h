/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/graph/inside_test.h>

#include <algorithm>
#include <cstddef>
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

/** \brief The size below which holes are not resolved at node v: the larger of its local
 *  radius and half the neighbourhood radius h at which it formed (a hole smaller than the
 *  neighbourhood it formed in cannot be told from the gap tracing leaves at a junction). */
inline double
holeScale(const NodeScales& scales, std::size_t v)
{
  return std::max(scales.radius[v], 0.5 * scales.h[v]);
}

/** \brief InsideTest::segmentInside for the segment between nodes a and b of the graph,
 *  with their local radii. */
inline bool
segmentInsideBetween(
    const InsideTest& inside, const Graph& graph, const NodeScales& scales, int a, int b)
{
  const auto i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
  return inside.segmentInside(graph.nodes[i], scales.radius[i], graph.nodes[j], scales.radius[j]);
}

/** \brief Remove spurs: branches from a junction to a free end shorter than factor times
 *  the junction's local radius, or than half the radius h at which its tip formed
 *  (bumps of the surface, not limbs).
 * \return the number of spurs removed */
int
pruneShortSpurs(Graph& graph, const NodeScales& scales, double factor);

/** \brief Merge junctions joined by a branch shorter than factor times the larger of their
 *  local radii into one junction at their mean. The absorbed nodes are left without edges.
 * \param[in,out] graph the skeleton
 * \param[in] scales per node radius (the h are not used)
 * \param[in] factor the merge length in local radii
 * \return the number of merges */
int
mergeCloseJunctions(Graph& graph, const NodeScales& scales, double factor);

/** \brief Join separate components by their shortest gaps (Kruskal over node pairs closer
 *  than twice the larger h), where the joining edge stays inside the shape. Then close the
 *  gaps of the same kind left between two free ends (degree 1) of pieces that the joins
 *  connected, where the path between the ends is longer than loop_factor times their
 *  scale max(radius, h/2): a hole of the shape (a ring traced in pieces), the rule of
 *  spanningSkeleton.
 * \return the number of edges added */
int
connectComponents(Graph& graph, const NodeScales& scales, const InsideTest& inside, double loop_factor);

/** \brief Drop components with fewer than min_nodes nodes, unless it is the only one.
 * \return the number of components dropped */
int
dropSmallComponents(Graph& graph, int min_nodes);

} // namespace l1skeleton
} // namespace pcl
