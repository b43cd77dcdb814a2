/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/branches/branch_candidates.h>

namespace pcl
{
namespace l1skeleton
{
std::vector<double>
smoothSigma(const std::vector<double>& sigma,
            const std::vector<int>& members,
            const Points& positions,
            const UniformGrid& grid,
            int k)
{
  std::vector<double> smoothed = sigma;
  std::vector<int> idx;
  std::vector<double> d2;
  for (const int i : members) {
    grid.nearestKSearch(positions[static_cast<std::size_t>(i)], k, idx, d2);
    if (idx.empty())
      continue;
    double sum = 0.0;
    for (const int j : idx)
      sum += sigma[static_cast<std::size_t>(j)];
    smoothed[static_cast<std::size_t>(i)] = sum / static_cast<double>(idx.size());
  }
  return smoothed;
}

} // namespace l1skeleton
} // namespace pcl
