/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/graph/graph_cleanup.h>
#include <pcl_l1skeleton/graph/inside_test.h>
#include <pcl_l1skeleton/recentering/recentering.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief One step-by-step walk of a free end along its tube (trackTube). */
struct TubeTrack
{
  Points centres;     //!< the centres of the cross-sections passed, in walking order
  int reached = -1;   //!< the node the walk ran into, or -1
  double length = 0.; //!< arc length from the end through the centres (to reached, if any)
  /** \brief Where the walk stopped: its last centre (the end itself when there is none), the
   *  direction it was heading and the tube radius it followed; zero direction when the end
   *  has none. */
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  /** \brief The direction the walk started in: the branch's at the end (freeEndDirection). */
  Eigen::Vector3d start_direction = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/** \brief Follow the tube ahead of the free end a through the input points, one
 *  cross-section at a time, until the walk runs into another node of the graph or the data
 *  stops describing a tube.
 *
 * Each step predicts the next centre one tube radius ahead along the walk's direction and
 * fits the cross-section there as re-centering does (recenterNode, at the scale
 * max(min_scale, 1.5 r), with a section window of 1.25 scales, and a slab twice as thick when
 * the thin one is refused: a thinly scanned stretch; for the first section, re-centering's
 * window of 2 scales when the narrow one is refused). The first fit sets the tube radius r
 * the walk follows (the nodes' local radius only estimates it before re-centering) and may
 * lie up to r from its prediction, as the end may be off the axis. A later step is taken
 * when its fit is accepted, its centre lies within 0.75 r of the prediction, its radius
 * within a factor 2 of r, and, from the third step on (the end's own direction is poor), the
 * walk turns by at most 30 degrees between centres; otherwise the walk stops:
 * a cap, the end of the data, or a section that another tube spoils (a junction or a corner).
 *
 * After each step, a node within the larger of r and its own radius of the new centre is
 * reached, unless it is one of a's own branch within loop_factor times its scale along it (the
 * nodes just behind the end). When the walk stops, the nearest node ahead of it (within 45
 * degrees) within 3 radii is reached, when the segment to it stays inside the shape
 * (InsideTest): a branch stops its sections a radius short of the tube it runs into. The walk
 * takes at most 64 steps, which only bounds its cost.
 * \param[in] graph the skeleton
 * \param[in] adjacency its adjacency lists
 * \param[in] scales per node the radius and the h at which it formed
 * \param[in] a a free end (degree 1)
 * \param[in] points the input points
 * \param[in] search radius search over points
 * \param[in] inside the test of the last segment to a node reached where the walk stopped
 * \param[in] min_scale the smallest scale of a fit (that of recenterSkeleton)
 * \param[in] loop_factor the knot size along a's branch, in units of its scale
 * \return the walk; no centres and direction zero when a is not a free end */
TubeTrack
trackTube(const Graph& graph,
          const std::vector<std::vector<int>>& adjacency,
          const NodeScales& scales,
          int a,
          const Points& points,
          const NeighborSearch& search,
          const InsideTest& inside,
          double min_scale,
          double loop_factor);

/** \brief Join free ends along their tubes, through the centres of the tubes'
 *  cross-sections (trackTube), to the node a walk runs into or where two walks meet.
 *
 * joinFacingEnds and joinEndsToBranches join along straight segments, tested by the
 * density of points along them (InsideTest). Where the density falls along a curved tube
 * (a ring whose far side is scanned ten times thinner than its near side), the contraction
 * leaves a gap that is longer than a straight join reaches, and the chord of the arc leaves
 * the tube. The cross-sections still fix the centreline there, however few points they hold.
 *
 * Every free end is walked on the graph as it is. Then, shortest walk first, a walk that
 * reached a node v adds its centres as nodes and the chain of edges from its end through them
 * to v. When v is not an end but lies within 2 radii, along its branch, of a free end, that
 * end's stretch is cut: the contraction hooked it off the axis (onto a thinly scanned tube's
 * wall) and the walk passed it by. Then, closest tips first, two walks that stopped where
 * their lines meet (ahead of both, within 4 radii, passing closer than a radius; nearly
 * parallel lines only when they face each other, side by side) are joined through their
 * centres and the point where the lines meet: two branches that run into one thinly scanned
 * corner from either side, each stopped by the other's tube, with no node there to reach.
 * The two tubes must make an angle of at least 75 degrees there (by their branches'
 * directions at the ends) and have radii within a factor 2: walks into a sharper corner
 * cannot be told from two limbs that lean together and touch. A join is made when both its
 * ends are still free and it links two pieces of the graph, or it closes a hole: the way
 * round through the graph is longer than loop_factor times the larger scale of the two
 * ends (max(radius, h/2)), and than the walks themselves. Each end takes at most one join.
 * The new nodes take the local radius of InsideTest and their end's h.
 * \param[in,out] graph the skeleton
 * \param[in,out] scales per node the radius and the h at which it formed; one entry per new
 *  node is appended
 * \param[in] points input points
 * \param[in] search radius search over points
 * \param[in] inside the local radius of the new nodes, and trackTube's test
 * \param[in] min_scale the smallest scale of a cross-section fit (that of recenterSkeleton)
 * \param[in] loop_factor cycles shorter than loop_factor * scale are not holes
 * \return the number of joins made */
int
joinEndsAlongTubes(Graph& graph,
                   NodeScales& scales,
                   const Points& points,
                   const NeighborSearch& search,
                   const InsideTest& inside,
                   double min_scale,
                   double loop_factor);

} // namespace l1skeleton
} // namespace pcl
