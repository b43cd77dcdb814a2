/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/parallel.h>
#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/contraction/contraction_stage.h>
#include <pcl_l1skeleton/contraction/contraction_step.h>
#include <pcl_l1skeleton/contraction/directionality.h>

#include <algorithm>

namespace pcl
{
namespace l1skeleton
{
int
contractAtRadius(const Points& points,
                 const std::vector<double>& weights,
                 const NeighborSearch& search,
                 SampleState& samples,
                 double h,
                 const Parameters& params,
                 const IterationCallback& on_iteration)
{
  std::vector<int> moving;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (samples.isMoving(i))
      moving.push_back(static_cast<int>(i));
  if (moving.empty())
    return 0;

  const int nthreads = resolveThreads(params.threads);
  (void)nthreads;
  std::vector<Eigen::Vector3d> next(moving.size());
  std::vector<double> moved(moving.size());
  UniformGrid grid;
  int iteration = 0;
  while (iteration < params.max_iterations_per_stage) {
    ++iteration;
    grid.build(samples.positionsWhere([&](std::size_t i) { return !samples.isRemoved(i); }), h);
    const auto n = static_cast<std::ptrdiff_t>(moving.size());
#pragma omp parallel num_threads(nthreads) if (n > 64)
    {
      std::vector<int> qi, si;
      std::vector<double> qd, sd;
#pragma omp for schedule(dynamic, 16)
      for (std::ptrdiff_t m = 0; m < n; ++m) {
        const auto i = static_cast<std::size_t>(moving[static_cast<std::size_t>(m)]);
        const Eigen::Vector3d& x = samples.x[i];
        search.radiusSearch(x, h, qi, qd);
        grid.radiusSearch(x, h, si, sd);
        si.erase(std::remove(si.begin(), si.end(), static_cast<int>(i)), si.end());
        // sigma_i^k of Eq. (4): the directionality at the current iterate.
        const double sigma = computeDirectionality(x, samples.x, si, h).sigma;
        next[static_cast<std::size_t>(m)] = contractionStep(x, points, weights, qi, qd, samples.x,
                                                            si, sigma, params.mu, h,
                                                            params.attraction_weight);
        moved[static_cast<std::size_t>(m)] = (next[static_cast<std::size_t>(m)] - x).norm();
      }
    }
    double total = 0.0; // serial sum: the same result whatever the thread count
    for (std::size_t m = 0; m < moving.size(); ++m) {
      samples.x[static_cast<std::size_t>(moving[m])] = next[m];
      total += moved[m];
    }
    if (on_iteration)
      on_iteration(iteration);
    if (total / static_cast<double>(moving.size()) < params.convergence_tolerance * h)
      break;
  }
  return iteration;
}

} // namespace l1skeleton
} // namespace pcl
