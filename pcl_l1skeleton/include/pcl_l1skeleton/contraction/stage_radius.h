/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

namespace pcl
{
namespace l1skeleton
{
/** \brief The neighbourhood radius of the next stage (Section 4.2):
 *  h_{k+1} = max(h0 + (k + 1) dh, (1 + min_relative_growth) h_k).
 *
 * The paper grows h by a constant dh = h0/2. Its relative steps shrink: +50% at the first
 * stage, +25% at the third, +5% at the tenth. h0 shrinks like 1/cbrt(|Q|) while the radius
 * at which a tube contracts is set by the tube, so a large scan runs many stages of nearly
 * the same h before its thick parts contract. At 30 iterations each, those stages drive the
 * samples of the thick parts into webs of short lines, which are traced as spurs and
 * detours (a 1M-point torus: 3 to 7 spurs and 1.4 to 1.8 times the true length, where 100K
 * points give a clean ring). A floor on the relative step keeps the paper's first stages
 * and stops the slow-down after them: 0.25 is the paper's own step at its third stage, so
 * h0, 1.5 h0, 2 h0 and 2.5 h0 are the paper's radii and every later stage is 1.25 times
 * the one before. min_relative_growth = 0 gives the paper's schedule, h_k = h0 + k dh.
 *
 * The additive candidate is computed from h0 (not as h_k + dh) so that the paper's schedule
 * is exactly h0 + k dh, without rounding accumulated over the stages.
 * \param[in] h the radius h_k of stage k
 * \param[in] h0 the initial radius
 * \param[in] dh the paper's growth per stage
 * \param[in] min_relative_growth the floor on h_{k+1} / h_k - 1 (0 or more)
 * \param[in] next_stage k + 1 */
double
nextStageRadius(double h, double h0, double dh, double min_relative_growth, int next_stage);

} // namespace l1skeleton
} // namespace pcl
