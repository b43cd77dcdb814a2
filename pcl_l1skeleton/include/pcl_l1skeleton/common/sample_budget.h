/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/parameters.h>

#include <cstddef>

namespace pcl
{
namespace l1skeleton
{
/** \brief Up to this many points, the ratio draws sample_ratio of them; above, the samples
 *  grow as |Q|^(2/3) (ratioSamples()). It is where the default ratio (5%) reaches the
 *  default minimum (2000 samples): below it the minimum decides, above it the growth. */
constexpr double kSampleGrowthPoints =
    Parameters{}.min_sample_count / Parameters{}.sample_ratio;
static_assert(kSampleGrowthPoints == 40000.0, "the documented sizes (40,000 points) assume it");

/** \brief The samples that sample_ratio draws from a cloud of the given number of points:
 *  ratio * |Q| up to kSampleGrowthPoints points, ratio * |Q| * (kSampleGrowthPoints / |Q|)^(1/3)
 *  above (continuous there).
 *
 *  Why: h0 = 2 d_bb / |Q|^(1/3), so a neighbourhood of h0 covers a part of the surface that
 *  shrinks as |Q|^(-2/3), and with a fixed ratio it holds samples that grow as |Q|^(1/3):
 *  at 1M points 2.15 times as many as at 100K, for the same skeleton (nodes h0 / 2 apart),
 *  at twice the cost. Growing as |Q|^(2/3) keeps the samples per neighbourhood of h0 at the
 *  level of 40,000 points, the largest cloud the minimum of 2000 samples decides: 3684 at
 *  100K, 7663 at 300K, 17,100 at 1M.
 *  Measured with the quality report (scan seed 0; docs/quality.md):
 *  - growth from 100,000 points instead of a fixed 5%: 23,208 samples at 1M instead of
 *    50,000; the noisy 1M torus 11.1 s instead of 19.8 s (docs/benchmark.md), the report at
 *    300K passed 32 of 48 cases instead of 28;
 *  - growth from 40,000 instead of 100,000: over method seeds 0 and 1, 67 of 96 cases at
 *    100K instead of 63, and 27 of the 32 clean and noisy cases at 1M instead of 28; 31 of
 *    48 at 300K (seed 0) instead of 32; the noisy 100K torus about 20% faster.
 *  (The paper draws 5% for Fig. 5; the authors' program a fixed 1000.) */
double
ratioSamples(double sample_ratio, std::size_t points);

/** \brief How many samples X the method draws from a cloud of the given number of points:
 *  sample_count when it is set, else ratioSamples() (5% of the points up to 40,000, Section
 *  3 and Fig. 5 of the paper) raised to min_sample_count; never more than the points. */
std::size_t
sampleCount(const Parameters& params, std::size_t points);

/** \brief K of Section 4.2 for the samples drawn from a cloud (sampleCount): sigma is
 *  smoothed over the K nearest samples, an area of the surface that shrinks as samples get
 *  denser. When min_sample_count raises the samples above ratioSamples(), K grows in
 *  proportion (rounded), so that sigma is smoothed over the area the paper's K covers at
 *  its ratio, at most twice sigma_smoothing_k. Otherwise sigma_smoothing_k.
 *
 *  Measured with the quality report: at 20,000 points (the minimum doubles the samples)
 *  K = 10 passes more clean and noisy cases than K = 5; at 5,000 points (the minimum draws
 *  8 times the ratio's samples) K = 10 passes more cases than K = 40.
 * \param[in] params the parameters
 * \param[in] points the points of the cloud */
int
sigmaSmoothingK(const Parameters& params, std::size_t points);

} // namespace l1skeleton
} // namespace pcl
