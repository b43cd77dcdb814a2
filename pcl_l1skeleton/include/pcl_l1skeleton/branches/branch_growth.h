/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/sample_state.h>
#include <pcl_l1skeleton/parameters.h>

namespace pcl
{
namespace l1skeleton
{
/** \brief Cell of the grids for nearest-sample queries among the samples at radius h, as a
 *  ratio of h: once samples have contracted, thousands lie within h and the nearest few far
 *  inside it, so cells of h would make every such query scan all of them. */
constexpr double kNearestCellRatio = 0.125;

/** \brief Outward unit direction of a traced chain at its front (or back) end: from the
 *  first chain sample at least span away from the end towards the end, or from the far end
 *  when no sample is that far; zero for a chain of fewer than two samples or of coincident
 *  samples. The last step alone is no direction once samples crowd: a large cloud gives
 *  thousands of samples within h, and a trace through them takes steps of a tiny fraction
 *  of h in any direction.
 */
Eigen::Vector3d
branchEndDirection(const SampleState& samples, const std::vector<int>& chain, bool front, double span);

/** \brief Branch detection after the contraction at radius h (Section 4.2): sigma of every
 *  moving sample by PCA over the moving samples within h, smoothed over the K nearest,
 *  candidates above the branch threshold, traced into branches. Traced samples become
 *  Branch (frozen, frozen_h = h) and are linked along their chain; candidates stepped over
 *  on an accepted branch are absorbed into its nearest sample (their links move there).
 * \return the number of new branches */
int
detectBranches(SampleState& samples, double h, const Parameters& params);

/** \brief Bridge points (Section 4.2): for every branch end that has no link beyond its
 *  chain, the nearest moving sample within h that lies ahead of the branch (angle between
 *  the end-to-sample vector and the branch direction below 90 degrees) is linked to the end
 *  and labelled Bridge; it keeps contracting and connects the branch to what forms later.
 * \return the number of bridges made */
int
selectBridgePoints(SampleState& samples, double h);

/** \brief Joints (Section 4.2, rule i): bridge points within joint_radius of each other
 *  collapse into one frozen branch sample at their mean, linked to all their branches; a
 *  bridge linked to two or more branch ends is a joint already and is frozen too.
 * \return the number of joints made */
int
collapseBridgesIntoJoints(SampleState& samples, double joint_radius, double h);

/** \brief Clean-up (Section 4.2, rule ii): a non-branch sample with no other sample within h
 *  is removed, and so is one within h/2 of a branch sample but not ahead of it (beside a
 *  branch, or near a branch's interior), which would only duplicate that branch. "Ahead"
 *  is within 45 degrees of the end's outward direction over a span of h/2
 *  (branchEndDirection), the scale of the test itself.
 * \param[in] threads threads of the loop over samples (0: all cores); the result does not
 *  depend on it
 * \return the number of samples removed */
int
removeStraySamples(SampleState& samples, double h, int threads = 0);

} // namespace l1skeleton
} // namespace pcl
