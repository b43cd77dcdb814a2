/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/sample_centerline.h>

#include <cmath>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
std::vector<Eigen::Vector3d>
sampleCenterline(const Centerline& centerline, double spacing)
{
  std::vector<Eigen::Vector3d> samples;
  if (!(std::isfinite(spacing) && spacing > 0.0))
    return samples;
  samples = centerline.nodes;
  const std::size_t num_nodes = centerline.nodes.size();
  for (const Edge& e : centerline.edges) {
    if (e[0] < 0 || e[1] < 0 || static_cast<std::size_t>(e[0]) >= num_nodes ||
        static_cast<std::size_t>(e[1]) >= num_nodes)
      continue;
    const Eigen::Vector3d& a = centerline.nodes[e[0]];
    const Eigen::Vector3d& b = centerline.nodes[e[1]];
    const double steps = std::ceil((b - a).norm() / spacing);
    for (double j = 1.0; j < steps; j += 1.0)
      samples.push_back(a + (j / steps) * (b - a));
  }
  return samples;
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
