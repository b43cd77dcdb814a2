/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/sample_state.h>

#include <cstdint>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief The thinning keeps at least this many samples within h of each survivor, and
 *  never thins a sample with fewer than twice this many (thinCrowdedSamples). The sums of
 *  Eq. (2) and (4) read 150 (kTargetSampleNeighbors), but a lower target thins the twigs
 *  that grow beside a crowded trunk before they form branches: on the noisy synthetic tree at
 *  1M points (3 draws) the coverage fell from 0.76 to 0.70 with 500, and held with 1000. At
 *  20,000 points a stage's sample neighbourhoods hold at most about 750 samples on average,
 *  and the report comes out unchanged; from 300,000 points on the later stages hold
 *  thousands. */
constexpr double kThinningTarget = 1000.0;

/** \brief The factor by which to thin a sample that has neighbors other samples within h:
 *  the largest power of two k with neighbors / k >= target, and 1 below 2 target (or for a
 *  count that is not a number). At most 2^62. */
std::uint64_t
thinningFactor(double neighbors, double target);

/** \brief Drop the contracting samples that a crowded neighbourhood does not need.
 *
 * The samples of Section 4.1 are 5% of the input, and as h grows they contract onto the
 * skeleton and crowd: at 1M points a neighbourhood of the later stages holds thousands of
 * them (a 100K-point scan, a tenth as many), where Eq. (2) and (4) need a few hundred
 * (kTargetSampleNeighbors, kThinningTarget). Tracing then keeps a few hundred of the 50,000 for the whole
 * skeleton and absorbs the rest, so the crowd only costs time, stage after stage.
 *
 * Sample indices[e] with neighbors[e] other samples within h is thinned by
 * k = thinningFactor(neighbors[e], target): it stays only if the low bits of its fixed rank
 * (indexRank) select one in s.keep_stride[i] * k, and then keep_stride[i] becomes that.
 * keep_stride[i] (1 at the start) is the thinning a sample has survived: the survivors of
 * one in 2 are thinned again by one in 4 to one in 8 of the original draw, never to one in 2
 * of themselves twice. Since the ranks of the samples around it are spread evenly, about one
 * in k of a crowd stays, at least target of the neighbors around each survivor.
 *
 * Only non-branch samples are dropped (label Removed): branch samples are frozen, and
 * bridges carry the links of the branches that grow from them. Each sample's verdict
 * depends on its own count, index and stride only, so the result does not depend on the
 * order of indices or on threads.
 * \param[in,out] s the samples: labels and keep_stride
 * \param[in] indices the samples to judge
 * \param[in] neighbors per entry of indices, the other non-removed samples within h
 * \param[in] target the neighbours a survivor keeps at least (> 0)
 * \return per entry of indices, 1 when the sample stays */
std::vector<char>
thinCrowdedSamples(SampleState& s,
                   const std::vector<int>& indices,
                   const std::vector<int>& neighbors,
                   double target);

} // namespace l1skeleton
} // namespace pcl
