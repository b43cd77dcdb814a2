/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/sample_state.h>
#include <pcl_l1skeleton/parameters.h>

#include <functional>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Called after each iteration with the iteration number (from 1). */
using IterationCallback = std::function<void(int iteration)>;

/** \brief Contract the moving samples at a fixed radius h by the fixed-point iteration of
 *  Eq. (4) (Section 4.1), over-relaxed by params.relaxation (omega: a sample moves omega
 *  times the step of Eq. (4); omega = 1 is the paper's iteration, to the bit), until the
 *  mean step of Eq. (4) falls below tolerance * h or the iteration cap is reached. The
 *  sums run in single precision over the points in cell order
 *  (PackedCloud, packedAttraction(), packedSampleSums()); attractionTerm(), repulsionTerm()
 *  and computeDirectionality() are their double-precision references. Where the last
 *  iteration's sample neighbourhoods held more than 300 samples on average, the repulsion
 *  and the PCA read every 2^k-th sample only (at least 150 per neighbourhood remain).
 *  Where the first iteration finds a non-branch sample with 2000 or more samples within h,
 *  the crowd is thinned for the rest of the stage (thinCrowdedSamples, to at least 1000 per
 *  neighbourhood, kThinningTarget): the samples dropped are labelled Removed. Frozen branch samples stay put
 *  but take part in the repulsion and the PCA of their neighbours. The update is of Jacobi
 *  type (all samples move from the same iterate), so the result does not depend on the
 *  order or the number of threads.
 * \param[in] points input points Q
 * \param[in] weights per input point 1/d_j (empty: no density weighting)
 * \param[in,out] samples sample positions and labels
 * \param[in] h neighbourhood radius of this stage
 * \param[in] params mu, attraction weight, relaxation, iteration cap, tolerance, threads
 * \param[in] on_iteration optional callback after each iteration
 * \param[in] thin_crowded_samples thin crowded neighbourhoods (the default); false keeps
 *            every sample moving, for tests of the sums alone
 * \return the number of iterations run */
int
contractAtRadius(const Points& points,
                 const std::vector<double>& weights,
                 SampleState& samples,
                 double h,
                 const Parameters& params,
                 const IterationCallback& on_iteration,
                 bool thin_crowded_samples = true);

} // namespace l1skeleton
} // namespace pcl
