/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/sample_budget.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl
{
namespace l1skeleton
{
double
ratioSamples(double sample_ratio, std::size_t points)
{
  const auto n = static_cast<double>(points);
  if (n <= kSampleGrowthPoints)
    return sample_ratio * n;
  return sample_ratio * n * std::cbrt(kSampleGrowthPoints / n);
}

std::size_t
sampleCount(const Parameters& p, std::size_t points)
{
  if (p.sample_count > 0)
    return std::min(static_cast<std::size_t>(p.sample_count), points);
  const auto by_ratio = static_cast<std::size_t>(std::llround(ratioSamples(p.sample_ratio, points)));
  const auto minimum = std::min(static_cast<std::size_t>(std::max(p.min_sample_count, 0)), points);
  return std::min(std::max(by_ratio, minimum), points);
}

int
sigmaSmoothingK(const Parameters& p, std::size_t points)
{
  const double by_ratio = ratioSamples(p.sample_ratio, points);
  const auto samples = static_cast<double>(sampleCount(p, points));
  if (p.sample_count > 0 || !(by_ratio > 0.0) || samples <= by_ratio)
    return p.sigma_smoothing_k;
  const double grown = std::round(p.sigma_smoothing_k * samples / by_ratio);
  // In double, and within int: twice a K near INT_MAX does not fit.
  const double cap = std::min(2.0 * p.sigma_smoothing_k,
                              static_cast<double>(std::numeric_limits<int>::max()));
  return static_cast<int>(std::min(grown, cap));
}

} // namespace l1skeleton
} // namespace pcl
