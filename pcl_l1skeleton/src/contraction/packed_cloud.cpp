/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/contraction/packed_cloud.h>

#include <cmath>

namespace pcl
{
namespace l1skeleton
{
void
PackedCloud::build(const Points& points, const std::vector<double>& weights, double cell_size)
{
  grid_.buildRunsOnly(points, cell_size);
  const Eigen::Vector3d& lo = grid_.boundsMin();
  const Eigen::Vector3d& hi = grid_.boundsMax();
  const bool any = (lo.array() <= hi.array()).all();
  origin_ = any ? Eigen::Vector3d(0.5 * (lo + hi)) : Eigen::Vector3d::Zero();
  const double extent = any ? (hi - lo).maxCoeff() : 0.0;
  int exponent = 0;
  if (extent > 0.0 && std::isfinite(extent))
    std::frexp(extent, &exponent); // extent = m 2^exponent, m in [0.5, 1)
  scale_ = std::ldexp(1.0, exponent);
  const std::vector<int>& index = grid_.sortedIndices();
  const std::size_t n = index.size();
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  w_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto j = static_cast<std::size_t>(index[k]);
    const Eigen::Vector3d p = (points[j] - origin_) / scale_;
    x_[k] = static_cast<float>(p.x());
    y_[k] = static_cast<float>(p.y());
    z_[k] = static_cast<float>(p.z());
    w_[k] = weights.empty() ? 1.0f : static_cast<float>(weights[j]);
  }
}

} // namespace l1skeleton
} // namespace pcl
