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

namespace
{
// Points are scanned in blocks of this many, each block's node pairs counted on their own
// and the counts summed at the end: the pairs of a whole cloud (many per point) never need
// to be held at once, and the result does not depend on how blocks go to threads.
constexpr std::ptrdiff_t kContactBlock = 4096;
// Cells of the contact grid, as a fraction of eps: rows clipped to the ball then read
// little more than the ball itself.
constexpr double kContactCellRatio = 0.5;

// Sorted (pair, count) of a list of node pairs.
std::vector<NodeContact>
countPairs(std::vector<Edge>& pairs)
{
  std::sort(pairs.begin(), pairs.end());
  std::vector<NodeContact> counted;
  for (std::size_t i = 0; i < pairs.size();) {
    std::size_t k = i;
    while (k < pairs.size() && pairs[k] == pairs[i])
      ++k;
    counted.push_back({pairs[i], static_cast<int>(k - i)});
    i = k;
  }
  return counted;
}
} // namespace

std::vector<NodeContact>
surfaceContacts(const Points& points, const std::vector<int>& node_of_point, double eps, int threads)
{
  // The scan runs over the points in the cell order of its own grid, with the node of each
  // entry stored in that order: consecutive queries read the same rows, and most neighbours
  // of a point belong to its own node, which one integer compare on contiguous memory
  // rules out before any distance is computed. The few other candidates are tested in
  // double precision, |q_k - q_j|^2 <= eps^2, so the contacts are exactly those of a
  // radius search.
  UniformGrid grid;
  grid.buildRunsOnly(points, kContactCellRatio * eps);
  const std::vector<int>& order = grid.sortedIndices();
  std::vector<int> node_in_order(order.size());
  for (std::size_t s = 0; s < order.size(); ++s)
    node_in_order[s] = node_of_point[static_cast<std::size_t>(order[s])];
  const double eps2 = eps * eps;
  const auto n = static_cast<std::ptrdiff_t>(order.size());
  const std::ptrdiff_t blocks = (n + kContactBlock - 1) / kContactBlock;
  std::vector<std::vector<NodeContact>> per_block(static_cast<std::size_t>(blocks));
  const int nthreads = resolveThreads(threads);
  (void)nthreads;
#pragma omp parallel num_threads(nthreads) if (blocks > 1)
  {
    std::vector<UniformGrid::Run> runs;
    std::vector<Edge> pairs;
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t blk = 0; blk < blocks; ++blk) {
      pairs.clear();
      const std::ptrdiff_t end = std::min(n, (blk + 1) * kContactBlock);
      for (std::ptrdiff_t s = blk * kContactBlock; s < end; ++s) {
        const int a = node_in_order[static_cast<std::size_t>(s)];
        if (a < 0)
          continue;
        const int j = order[static_cast<std::size_t>(s)];
        const Eigen::Vector3d& p = points[static_cast<std::size_t>(j)];
        grid.radiusRuns(p, eps, runs);
        for (const auto& run : runs)
          for (std::uint32_t t = run[0]; t < run[1]; ++t) {
            const int b = node_in_order[t];
            if (b == a || b < 0)
              continue;
            const int k = order[t];
            if (k <= j) // each point pair once
              continue;
            if ((points[static_cast<std::size_t>(k)] - p).squaredNorm() <= eps2)
              pairs.push_back({std::min(a, b), std::max(a, b)});
          }
      }
      per_block[static_cast<std::size_t>(blk)] = countPairs(pairs);
    }
  }
  // Sum the counts of each pair over the blocks (serially: the same whatever the threads).
  std::vector<NodeContact> all;
  for (const auto& c : per_block)
    all.insert(all.end(), c.begin(), c.end());
  std::sort(all.begin(), all.end(),
            [](const NodeContact& x, const NodeContact& y) { return x.nodes < y.nodes; });
  std::vector<NodeContact> contacts;
  for (const auto& c : all) {
    if (!contacts.empty() && contacts.back().nodes == c.nodes)
      contacts.back().count += c.count;
    else
      contacts.push_back(c);
  }
  return contacts;
}

} // namespace l1skeleton
} // namespace pcl
