/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/contraction/density_weights.h>
#include <pcl_l1skeleton/common/parallel.h>
#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/contraction/kernel.h>

#include <algorithm>

namespace pcl
{
namespace l1skeleton
{
std::vector<double>
computeDensityWeights(const Points& points, const NeighborSearch& search, double h_d, int threads)
{
  std::vector<double> weights = computeDensities(points, search, h_d, threads);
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
  std::vector<double> sorted = densities;
  const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  const double ref = *mid / floor_ratio;
  for (std::size_t j = 0; j < densities.size(); ++j) {
    const double d = densities[j];
    weights[j] = d >= ref ? 1.0 / d : d / (ref * ref);
  }
  return weights;
}

std::vector<double>
computeDensities(const Points& points, const NeighborSearch& search, double h_d, int threads)
{
  std::vector<double> weights(points.size(), 1.0);
  // Visit the points cell by cell: consecutive queries then read the same part of the
  // search structure, which stays in cache. Each density is computed alone, so the order
  // changes no value.
  const std::vector<int> order = cellOrder(points, h_d);
  const auto n = static_cast<std::ptrdiff_t>(order.size());
  const int nthreads = resolveThreads(threads);
  (void)nthreads;
#pragma omp parallel num_threads(nthreads) if (n > 1000)
  {
    std::vector<int> idx;
    std::vector<double> d2;
#pragma omp for schedule(dynamic, 256)
    for (std::ptrdiff_t o = 0; o < n; ++o) {
      const int j = order[static_cast<std::size_t>(o)];
      const auto& q = points[static_cast<std::size_t>(j)];
      search.radiusSearch(q, h_d, idx, d2);
      double density = 1.0;
      for (std::size_t k = 0; k < idx.size(); ++k)
        if (idx[k] != j) // the point itself is not its own neighbour (j' != j)
          density += theta(d2[k], h_d);
      weights[static_cast<std::size_t>(j)] = density;
    }
  }
  return weights;
}

} // namespace l1skeleton
} // namespace pcl
