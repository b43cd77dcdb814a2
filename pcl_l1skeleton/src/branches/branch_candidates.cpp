/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/branches/branch_candidates.h>
#include <pcl_l1skeleton/common/parallel.h>

namespace pcl
{
namespace l1skeleton
{
std::vector<double>
smoothSigma(const std::vector<double>& sigma,
            const std::vector<int>& members,
            const Points& positions,
            const UniformGrid& grid,
            int k,
            int threads)
{
  // Each member's mean reads the unsmoothed sigma only: threads change nothing.
  std::vector<double> smoothed = sigma;
  const auto n = static_cast<std::ptrdiff_t>(members.size());
  const int nthreads = resolveThreads(threads);
  (void)nthreads;
#pragma omp parallel num_threads(nthreads) if (n > 256)
  {
    std::vector<int> idx;
    std::vector<double> d2;
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t m = 0; m < n; ++m) {
      const auto i = static_cast<std::size_t>(members[static_cast<std::size_t>(m)]);
      grid.nearestKSearch(positions[i], k, idx, d2);
      if (idx.empty())
        continue;
      double sum = 0.0;
      for (const int j : idx)
        sum += sigma[static_cast<std::size_t>(j)];
      smoothed[i] = sum / static_cast<double>(idx.size());
    }
  }
  return smoothed;
}

} // namespace l1skeleton
} // namespace pcl
