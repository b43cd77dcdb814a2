/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief How well the data around a chain of skeleton nodes run along it. */
struct ChainAxisSupport
{
  int probes = 0;             //!< probes placed along the chain
  int judged = 0;             //!< probes whose window had a clear axis and enough points
  double median_cosine = 1.0; //!< median |cos| between that axis and the chain (1 when none)
};

/** \brief Whether the input points around a chain of nodes run along the chain.
 *
 * Probes lie along the chain's polyline half a local radius apart (the radius interpolated
 * between the nodes), none within a local radius of either end, where a junction's
 * surroundings hold several tubes. At each, the principal axis of the input points within
 * 4 local radii is compared with the chain's direction there (the chord between the points
 * a local radius before and after). Around the skeleton of a tube that window holds a piece
 * of the tube, longer than it is wide, whose axis is the tube's. A chain that the
 * contraction laid across the gap between two tubes side by side (the coils of a helix) has
 * those tubes' surfaces around it, and their axis crosses it.
 *
 * A probe is judged only where its window holds at least 10 points and half the median
 * count of the chain's windows (a stretch the scanner barely saw holds a few points of the
 * rim or outliers, whatever their axis), and where the axis is clear: the largest
 * eigenvalue of the points' scatter at least twice the next (not a sheet, a blob or noise).
 * \param[in] graph the skeleton
 * \param[in] chain node indices along the chain, its two ends included
 * \param[in] radius local radius per node (InsideTest::localRadius)
 * \param[in] points the input points Q
 * \param[in] search radius search over points */
ChainAxisSupport
chainAxisSupport(const Graph& graph,
                 const std::vector<int>& chain,
                 const std::vector<double>& radius,
                 const Points& points,
                 const NeighborSearch& search);

/** \brief Cut the chains on cycles of the skeleton that the data do not run along.
 *
 * A chain between two nodes of degree other than 2 that lies on a cycle (its ends stay
 * connected without it, or it returns to its junction) is cut when at least 2 of its
 * probes, and at least a quarter of them, are judged by chainAxisSupport and their median
 * cosine is below 0.6 (53 degrees). Where fewer are judged, most windows show no clear
 * axis: the local radius misjudges the tube there (a tube scanned from one side), and the
 * few clear windows are no evidence.
 * Chains are cut from the worst supported on, each checked again against the graph the
 * earlier cuts left, so that a cut never disconnects the skeleton. Closed loops without a
 * junction are left alone. The interior nodes of a cut chain are left without edges.
 *
 * Why 0.6 and a quarter (the 20K report's 384 cases, seeds 0-7): the 832 judged chains on
 * the true holes of the torus, the ladder and the cube had median cosines of 0.735 or more
 * (95% above 0.978) and none is cut, while the chains cut on false loops (across the
 * non-uniform helix's coils, a figure's or a tree's limbs) had 0.05 to 0.56; false loops
 * along the data (medians up to 0.97) stay. Without the quarter, chains with 4% or 5% of
 * their probes judged were cut, among them a ladder's rung, a true hole.
 * \param[in,out] graph the skeleton
 * \param[in] radius local radius per node
 * \param[in] points the input points Q
 * \param[in] search radius search over points
 * \return the number of chains cut */
int
cutUnsupportedCycleChains(Graph& graph,
                          const std::vector<double>& radius,
                          const Points& points,
                          const NeighborSearch& search);

} // namespace l1skeleton
} // namespace pcl
