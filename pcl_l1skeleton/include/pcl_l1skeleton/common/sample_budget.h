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
/** \brief How many samples X the method draws from a cloud of the given number of points:
 *  sample_count when it is set, else sample_ratio of the points (5%, Section 3 and Fig. 5 of
 *  the paper) raised to min_sample_count; never more than the points. */
std::size_t
sampleCount(const Parameters& params, std::size_t points);

/** \brief K of Section 4.2 for the samples drawn from a cloud (sampleCount): sigma is
 *  smoothed over the K nearest samples, an area of the surface that shrinks as samples get
 *  denser. When min_sample_count raises the samples above sample_ratio of the points, K grows in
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
