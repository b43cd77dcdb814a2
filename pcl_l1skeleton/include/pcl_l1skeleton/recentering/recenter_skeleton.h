/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/recentering/recentering.h>

#include <algorithm>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief The local scale of a node's cross-section fit: max(min_scale, 1.5 radius). The fit
 *  looks within RecenteringOptions::search_ratio times this, so that a node off-centre
 *  towards the seen side of a tube still reaches the far rim. recenterSkeleton and the walks
 *  along tubes (trackTube) fit their sections at this scale. */
inline double
sectionScale(double min_scale, double radius)
{
  return std::max(min_scale, 1.5 * radius);
}

/** \brief Re-center every branch of a skeleton (Section 4.4): each node inside a branch
 *  (degree 2) moves to the centre of the ellipse fitted to the input points near its normal
 *  plane, when the fit is accepted; the ends are aligned with their branches
 *  (alignTipsWithBranches); then each branch is smoothed once more with its junctions and
 *  ends fixed. Junctions keep their position: their normal plane is not
 *  defined by one branch. A node whose cross-section window holds a junction is fitted
 *  without the loose fit of a noisy tube (RecenteringOptions::max_noisy_rms_ratio): its
 *  section cuts the other branches' tubes too, and a circle round two of them can fit as
 *  loosely as a noisy tube. A node whose fits are all refused is fitted once more, under the
 *  same tests, at the scale of its section's circle (RecenteredNode::section_radius) when
 *  that scale is larger and the circle lies within the first window: on a tube scanned from
 *  one side the contraction leaves the node by the seen surface, radius[v] is a fraction of
 *  the tube's, and the centre lies farther from the node than that scale lets it move. The
 *  second fit is taken only when its radius is within 25% of that circle's: its wider window
 *  may reach another tube, and a circle round parts of two can pass the tests.
 * \param[in,out] graph the skeleton (positions change, topology does not)
 * \param[in,out] radius per node thickness: replaced by sqrt(a b) of accepted fits
 * \param[in] points input points
 * \param[in] search radius search over points
 * \param[in] min_scale the smallest local scale of a fit; a node's scale is
 *  max(min_scale, 1.5 radius[v]), and its cross-section the points within 2 scales of it
 *  (RecenteringOptions::search_ratio). The skeletonizer passes h0 / 2.
 * \param[in] options the fitting options (ratios of the local scale)
 * \param[in] threads number of threads (0: all); the result does not depend on it
 * \return the number of nodes moved */
int
recenterSkeleton(Graph& graph,
                 std::vector<double>& radius,
                 const Points& points,
                 const NeighborSearch& search,
                 double min_scale,
                 const RecenteringOptions& options,
                 int threads);

/** \brief Put each free end on the line of the last edge of its branch, no farther along
 *  it than the input points go.
 *
 * A tip's cross-section is a cap (or the rim of an open tube), which the ellipse fit cannot
 * use, so re-centering leaves tips where the contraction and extendTips() put them: often
 * hooked off the axis by most of a radius, on an open end even outside the tube. The last
 * two nodes a, b behind the tip e, re-centred, give the axis d = (a - b) / |a - b|; e moves
 * to a + s d with s = (e - a) . d, but s at most as far as the input points within 1.5
 * radius of the axis ahead of a reach along d (the mean of their last quarter radius). An end whose neighbour is not inside a
 * branch (degree 2), that lies behind a, or that has no input point ahead of a in that
 * tube, stays.
 * \param[in,out] graph the skeleton
 * \param[in] radius per node local radius
 * \param[in] points input points
 * \param[in] search radius search over points
 * \return the number of ends moved */
int
alignTipsWithBranches(Graph& graph,
                      const std::vector<double>& radius,
                      const Points& points,
                      const NeighborSearch& search);

} // namespace l1skeleton
} // namespace pcl
