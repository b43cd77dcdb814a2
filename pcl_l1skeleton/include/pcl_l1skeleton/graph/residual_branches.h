/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/graph/inside_test.h>
#include <pcl_l1skeleton/graph/surface_adjacency.h>

#include <limits>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Where an input point lies from a skeleton: the nearest point of its edges, given
 *  as the end of that edge nearer to it (node, -1 when the skeleton has no node) and the
 *  squared distance to it (sqr_distance). It has the layout of NearestNode, whose array
 *  distancesToSkeleton turns into these in place. */
using SkeletonDistance = NearestNode;

/** \brief For each listed input point, the nearest point of the edges at its nearest node
 *  (a node without edges counts as a point). On a skeleton whose nodes lie a fraction of a
 *  tube radius apart along its branches that is the nearest point of the whole skeleton,
 *  except where two branches pass closer than that.
 * \param[in] graph the skeleton
 * \param[in] points the input points
 * \param[in] which the indices of the points to measure, or nullptr for every point
 * \param[in] nearest per listed point its nearest node of graph (nearestNodes over the
 *  same points, in the same order). Taken by value: its array is returned, each entry
 *  replaced by the point's distance, so that the two are never held at once (16 bytes per
 *  point each)
 * \param[in] threads number of threads (0: all); the result does not depend on it
 * \return per listed point, in the order of which, where it lies from the skeleton */
std::vector<SkeletonDistance>
distancesToSkeleton(const Graph& graph,
                    const Points& points,
                    const std::vector<int>* which,
                    std::vector<NearestNode> nearest,
                    int threads);

/** \brief Give a branch to every short limb of the data that the skeleton does not explain.
 *
 * A branch only a few times longer than it is thick (a tree's twig) never shows as a branch
 * in the contraction: its samples reach its axis only once h is a few times its radius, and
 * by then their neighbourhoods take in the parent too. The skeleton passes it by, and the
 * points of its far part lie farther from the skeleton than any tube's own surface.
 *
 * Each node's surface radius is the 0.35 quantile of the distances of the points nearest to
 * it (distancesToSkeleton); a point more than 2 surface radii from the skeleton is
 * residual. Residual points linked within h0 / 4, at least 30 of them, form a limb's
 * cluster. Its branch grows from the node where the line from the cluster's farthest point
 * (from its nearest node) back through its centroid meets the skeleton (the nearest node
 * whose surface radius that line passes within), or else from that nearest node, to the
 * farthest point stepped back by the cluster's radius about the branch (the cap). It is
 * laid when it is at least 2 surface radii of its node long and at most 2 h0 long (the
 * contraction found every longer limb; a lost long tube is recoverUncoveredTubes' case),
 * makes 30 degrees or more with every edge at its node (residual points along an edge's
 * line are that tube, badly explained), stays inside the data (InsideTest), and has points
 * in 8 of 12 sectors round its axis (a tube, not a patch of one side of a noisy one-sided
 * scan, a flat fin or a streak of outliers). Its nodes are re-centred (recenterSkeleton)
 * with the node it grows from held fixed.
 *
 * A branched limb (a sub-branch with twigs) gets its farthest reach first: the search runs
 * again over the points still residual, up to 6 rounds. A cluster more than half of whose
 * points already had a branch laid for it gets no second one.
 * \param[in,out] graph the skeleton: branches are appended
 * \param[in,out] radius per node its radius; the new nodes' are appended
 * \param[in] points the input points
 * \param[in] search radius search over points
 * \param[in] inside inside test over points
 * \param[in] h0 the initial neighbourhood radius
 * \param[in] node_spacing spacing of the new branches' nodes
 * \param[in] min_scale the smallest scale of the re-centering's fits (recenterSkeleton)
 * \param[in] threads number of threads (0: all); the result does not depend on it
 * \param[in] nearest empty, or per input point its nearest node of graph as it is
 *  (nearestNodes): the first round's search, which the caller's point map made already.
 *  Taken by value and freed once used, so that the caller can move it in and the array
 *  does not outlive its use (it is 16 bytes per point, at the graph phase's peak)
 * \return the number of branches added */
int
recoverResidualBranches(Graph& graph,
                        std::vector<double>& radius,
                        const Points& points,
                        const NeighborSearch& search,
                        const InsideTest& inside,
                        double h0,
                        double node_spacing,
                        double min_scale,
                        int threads,
                        std::vector<NearestNode> nearest = {});

} // namespace l1skeleton
} // namespace pcl
