/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/graph/graph_cleanup.h>
#include <pcl_l1skeleton/graph/inside_test.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Outward direction of the branch at a free end a (a node of degree 1): from the
 *  first node at least span from a along the branch (or the last node before a junction or
 *  another end) to a. Over a span rather than the last edge, as branchEndDirection does for
 *  the samples, because the last node of a traced branch often hooks sideways.
 * \param[in] adjacency the graph's adjacency lists
 * \return a unit vector, or zero when a has no edge or its branch has no length */
Eigen::Vector3d
freeEndDirection(const Graph& graph,
                 const std::vector<std::vector<int>>& adjacency,
                 int a,
                 double span);

/** \brief Whether the segment from the free end a to the point `to` continues a's branch:
 *  it is within 70 degrees of freeEndDirection(graph, adjacency, a, span). The 70 degrees
 *  let a gap on a curved branch through: on an arc the chord turns from each end's tangent
 *  by half the arc's angle, and the end direction, taken over a span, turns the other way.
 *  False when a is not a free end (degree 1). */
bool
continuesFreeEnd(const Graph& graph,
                 const std::vector<std::vector<int>>& adjacency,
                 int a,
                 const Eigen::Vector3d& to,
                 double span);

/** \brief Join pieces of a skeleton across gaps in the data (what a scanner leaves behind
 *  an occluding part, or where the density falls): two free ends are joined when they are
 *  closer than twice the larger h at which they formed (the reach of connectComponents) and
 *  face each other: the segment between them continues both (continuesFreeEnd over
 *  max(radius, h/2)).
 *
 * connectComponents joins only where the joining segment stays inside the shape, which a
 * gap in the data is not. Facing ends tell such a gap from the space between two parts of
 * a shape: two parallel tubes end side by side, pointing the same way, and the tips of
 * the arms of a star point away from each other.
 *
 * Two ends of different components are always joined. Two ends of one component are
 * joined only when the new edge closes a hole (closesHole with loop_factor): the way round
 * is long, as in a ring or a cell whose scan has a gap; a short way round is a knot.
 * Each end takes at most one join, the shortest pairs first. The edges are normalized
 * (normalizeEdges()) before the ends are found, so that a doubled edge hides no end, and
 * again after the joins.
 * \param[in,out] graph the skeleton
 * \param[in] scales per node the radius and the h at which it formed
 * \param[in] loop_factor cycles shorter than loop_factor * scale are not holes
 * \param[out] joins when not null, the edges added ({a, b} with a < b, in the order
 *  they were chosen)
 * \return the number of edges added */
int
joinFacingEnds(Graph& graph,
               const NodeScales& scales,
               double loop_factor,
               std::vector<Edge>* joins = nullptr);

/** \brief Join the pieces of a finished (re-centred) skeleton whose free ends face each
 *  other: joinFacingEnds with every node at the scale h, between different pieces only (no
 *  new cycle), and each join laid out as a chain of nodes at most spacing apart whose radius
 *  runs linearly from one end's to the other's.
 *
 * Before re-centering a tube scanned from one side has its nodes by the seen surface, and
 * the ends of two pieces on either side of a stretch the scanner did not see (a coil of a
 * helix hidden behind the one in front) need not face each other; once the ends lie on the
 * axis (alignTipsWithBranches) they do.
 * \param[in,out] graph the skeleton
 * \param[in,out] radius per node radius; the new nodes' are appended
 * \param[in] h the scale of every node (the reach of a join is twice it)
 * \param[in] spacing the largest spacing of the nodes along a join (> 0)
 * \return the number of joins */
int
joinFacingPieces(Graph& graph, std::vector<double>& radius, double h, double spacing);

/** \brief Join free ends that run into another branch across a stretch the tracing left
 *  empty (a corner or a T whose tube was scanned thinly, or from one side only).
 *
 * The contraction stops a branch short of where it meets another when the samples there
 * are too few to trace (a sparse or half-seen stretch): the end points at the other
 * branch's tube, with the data continuing between them. The point-to-node contacts of
 * spanningSkeleton do not see it once the stretch is longer than the reach of a node's
 * points, and joinFacingEnds needs two ends.
 *
 * A free end a is joined to the nearest node v such that: v lies within the reach of a join
 * (twice the larger h of the two, as in joinFacingEnds), ahead of a (continuesFreeEnd over
 * holeScale(a)); the segment a-v stays inside the shape (InsideTest, the test of
 * connectComponents); and the new edge closes a hole (closesHole with loop_factor) or joins
 * two components. Each end takes at most one join, the shortest first.
 * \param[in,out] graph the skeleton
 * \param[in] scales per node the radius and the h at which it formed
 * \param[in] inside the test that a new edge stays in the shape
 * \param[in] loop_factor cycles shorter than loop_factor * scale are not holes
 * \return the number of edges added */
int
joinEndsToBranches(Graph& graph, const NodeScales& scales, const InsideTest& inside, double loop_factor);

/** \brief Drop the free ends whose branch is a second trace of another branch's tube.
 *
 * Tracing sometimes follows one tube twice from a junction, on either side of its axis,
 * and one trace ends beside the other; or a branch runs into a tube beside the branch
 * already there. Left alone, the second trace is a spur that re-centering then lays onto
 * the first (a 3000-point torus of the CLI tests showed a junction and an end so in 9 of 20
 * sampling seeds).
 *
 * A free end a touches a node v when they are at most the larger of their local radii
 * apart (a lies inside v's tube) and v is not one of the nodes of a's own branch within the
 * knot size (loop_factor times a's scale along it), which are spaced closer than a radius.
 * Then, against the nearest node it touches:
 * - when a's branch hugs another tube from the tip (every node within 1.5 times the touch
 *   distance of some other node) for twice a's scale, or all the way to its junction, the
 *   hugging stretch is removed;
 * - when a's branch, back to its junction, and v's form a knot (the cycle a merge would
 *   close is no hole: closesHole with loop_factor), a's branch is removed up to that
 *   junction;
 * - otherwise (a branch meeting another at a corner or a T, or curling onto itself) it
 *   stays. Such ends are not joined to what they touch: on the 100K tree a mis-traced
 *   branch that ran into the trunk would close a false loop.
 * Removed nodes are left without edges (compact the graph afterwards).
 * \param[in,out] graph the skeleton
 * \param[in] scales per node the radius and the h at which it formed
 * \param[in] loop_factor cycles shorter than loop_factor * scale are not holes
 * \return the number of ends whose branch was cut back */
int
dropDoubledTips(Graph& graph, const NodeScales& scales, double loop_factor);

} // namespace l1skeleton
} // namespace pcl
