/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/branches/branch_growth.h>

namespace pcl
{
namespace l1skeleton
{
Eigen::Vector3d
branchEndDirection(const SampleState& s, const std::vector<int>& chain, bool front, double span)
{
  const std::size_t n = chain.size();
  if (n < 2)
    return Eigen::Vector3d::Zero();
  // The k-th sample from the chosen end.
  const auto from_end = [&](std::size_t k) -> const Eigen::Vector3d& {
    return s.x[static_cast<std::size_t>(front ? chain[k] : chain[n - 1 - k])];
  };
  const Eigen::Vector3d& end = from_end(0);
  std::size_t k = 1;
  while (k + 1 < n && (from_end(k) - end).squaredNorm() < span * span)
    ++k;
  const Eigen::Vector3d d = end - from_end(k);
  const double len = d.norm();
  return len > 0.0 ? Eigen::Vector3d(d / len) : Eigen::Vector3d::Zero();
}
} // namespace l1skeleton
} // namespace pcl
