/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/parallel.h>
#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/graph/surface_adjacency.h>

#include <algorithm>

namespace pcl
{
namespace l1skeleton
{
std::vector<int>
assignPointsToNodes(const Points& points,
                    const Points& nodes,
                    const std::vector<double>& limit,
                    double cell,
                    int threads)
{
  std::vector<int> node_of(points.size(), -1);
  if (nodes.empty())
    return node_of;
  UniformGrid grid;
  grid.build(nodes, cell);
  const auto n = static_cast<std::ptrdiff_t>(points.size());
  const int nthreads = resolveThreads(threads);
  (void)nthreads;
#pragma omp parallel num_threads(nthreads) if (n > 2000)
  {
    std::vector<int> idx;
    std::vector<double> d2;
#pragma omp for schedule(static)
    for (std::ptrdiff_t j = 0; j < n; ++j) {
      grid.nearestKSearch(points[static_cast<std::size_t>(j)], 1, idx, d2);
      if (idx.empty())
        continue;
      const double l = limit[static_cast<std::size_t>(idx[0])];
      if (d2[0] <= l * l)
        node_of[static_cast<std::size_t>(j)] = idx[0];
    }
  }
  return node_of;
}

std::vector<NodeContact>
surfaceContacts(const Points& points,
                const NeighborSearch& search,
                const std::vector<int>& node_of_point,
                double eps,
                int threads)
{
  const auto n = static_cast<std::ptrdiff_t>(points.size());
  const int nthreads = resolveThreads(threads);
  // Per point the node pairs it sees; merged serially afterwards so that the result does
  // not depend on the thread count.
  std::vector<std::vector<Edge>> seen(points.size());
  (void)nthreads;
#pragma omp parallel num_threads(nthreads) if (n > 2000)
  {
    std::vector<int> idx;
    std::vector<double> d2;
#pragma omp for schedule(dynamic, 256)
    for (std::ptrdiff_t j = 0; j < n; ++j) {
      const int a = node_of_point[static_cast<std::size_t>(j)];
      if (a < 0)
        continue;
      search.radiusSearch(points[static_cast<std::size_t>(j)], eps, idx, d2);
      auto& out = seen[static_cast<std::size_t>(j)];
      for (const int k : idx) {
        if (k <= j)
          continue; // each point pair once
        const int b = node_of_point[static_cast<std::size_t>(k)];
        if (b >= 0 && b != a)
          out.push_back({std::min(a, b), std::max(a, b)});
      }
    }
  }
  std::vector<Edge> all;
  for (const auto& s : seen)
    all.insert(all.end(), s.begin(), s.end());
  std::sort(all.begin(), all.end());
  std::vector<NodeContact> contacts;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t k = i;
    while (k < all.size() && all[k] == all[i])
      ++k;
    contacts.push_back({all[i], static_cast<int>(k - i)});
    i = k;
  }
  return contacts;
}

} // namespace l1skeleton
} // namespace pcl
