/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/points_ahead.h>

#include <algorithm>

namespace pcl
{
namespace l1skeleton
{
void
pointsAhead(const Points& points,
            const NeighborSearch& search,
            const Eigen::Vector3d& origin,
            const Eigen::Vector3d& d,
            double search_radius,
            double tube_radius,
            std::vector<double>& t)
{
  t.clear();
  if (!(search_radius > 0.0))
    return;
  std::vector<int> idx;
  std::vector<double> d2;
  search.radiusSearch(origin, search_radius, idx, d2);
  for (const int j : idx) {
    const Eigen::Vector3d v = points[static_cast<std::size_t>(j)] - origin;
    const double s = v.dot(d);
    if (s > 0.0 && (v - s * d).norm() <= tube_radius)
      t.push_back(s);
  }
  std::sort(t.begin(), t.end());
}

} // namespace l1skeleton
} // namespace pcl
