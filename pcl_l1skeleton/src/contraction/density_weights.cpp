/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/contraction/density_weights.h>
#include <pcl_l1skeleton/common/order_statistics.h>
#include <pcl_l1skeleton/common/parallel.h>
#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/contraction/packed_cloud.h>
#include <pcl_l1skeleton/contraction/packed_kernels.h>

#include <algorithm>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// Cells of the density grid, as a fraction of h_d: rows clipped to the ball then read
// little more than the ball itself.
constexpr double kDensityCellRatio = 0.5;
} // namespace

std::vector<double>
computeDensityWeights(const Points& points, double h_d, int threads)
{
  std::vector<double> weights = computeDensities(points, h_d, threads);
  for (auto& w : weights)
    w = 1.0 / w;
  return weights;
}

std::vector<double>
outlierSafeWeights(const std::vector<double>& densities, double floor_ratio)
{
  std::vector<double> weights(densities.size(), 1.0);
  if (densities.empty())
    return weights;
  const double ref = upperMedian(densities) / floor_ratio;
  for (std::size_t j = 0; j < densities.size(); ++j) {
    const double d = densities[j];
    weights[j] = d >= ref ? 1.0 / d : d / (ref * ref);
  }
  return weights;
}

std::vector<double>
computeDensities(const Points& points, double h_d, int threads)
{
  std::vector<double> densities(points.size(), 1.0);
  // The points in single precision and in the cell order of a grid, as the contraction
  // reads them: each density is one pass over a few contiguous runs, eight entries per
  // instruction, and consecutive points (in cell order) read the same runs from cache.
  PackedCloud cloud;
  cloud.build(points, {}, kDensityCellRatio * h_d);
  const auto n = static_cast<std::ptrdiff_t>(cloud.size());
  const int nthreads = resolveThreads(threads);
  (void)nthreads;
#pragma omp parallel num_threads(nthreads) if (n > 1000)
  {
    std::vector<UniformGrid::Run> runs;
#pragma omp for schedule(dynamic, 256)
    for (std::ptrdiff_t s = 0; s < n; ++s) {
      const auto j = static_cast<std::size_t>(cloud.index()[s]);
      cloud.grid().radiusRuns(points[j], h_d, runs);
      // The sum includes the point's own entry, theta(0) = 1: the 1 + of d_j.
      densities[j] = packedThetaSum(cloud, runs, points[j], h_d);
    }
  }
  return densities;
}

} // namespace l1skeleton
} // namespace pcl
