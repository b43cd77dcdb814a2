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
namespace
{
// The nearest node of points[pointOf(k)] for k < count, in order.
template <typename PointOf>
std::vector<NearestNode>
nearestNodesOf(const Points& points, std::size_t count, PointOf pointOf, const Points& nodes, double cell, int threads)
{
  std::vector<NearestNode> nearest(count);
  if (nodes.empty())
    return nearest;
  UniformGrid grid;
  grid.build(nodes, cell);
  const auto n = static_cast<std::ptrdiff_t>(count);
  const int nthreads = resolveThreads(threads);
  (void)nthreads;
#pragma omp parallel num_threads(nthreads) if (n > 2000)
  {
    std::vector<int> idx;
    std::vector<double> d2;
#pragma omp for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      grid.nearestKSearch(points[pointOf(static_cast<std::size_t>(k))], 1, idx, d2);
      if (!idx.empty())
        nearest[static_cast<std::size_t>(k)] = {idx[0], d2[0]};
    }
  }
  return nearest;
}
} // namespace

std::vector<NearestNode>
nearestNodes(const Points& points, const Points& nodes, double cell, int threads)
{
  return nearestNodesOf(points, points.size(), [](std::size_t k) { return k; }, nodes, cell, threads);
}

std::vector<NearestNode>
nearestNodes(const Points& points,
             const std::vector<int>& which,
             const Points& nodes,
             double cell,
             int threads)
{
  return nearestNodesOf(
      points, which.size(), [&](std::size_t k) { return static_cast<std::size_t>(which[k]); }, nodes,
      cell, threads);
}

std::vector<int>
nodesWithinLimits(const std::vector<NearestNode>& nearest, const std::vector<double>& limit)
{
  std::vector<int> node_of(nearest.size(), -1);
  for (std::size_t j = 0; j < nearest.size(); ++j) {
    const NearestNode& m = nearest[j];
    if (m.node < 0)
      continue;
    const double l = limit[static_cast<std::size_t>(m.node)];
    if (m.sqr_distance <= l * l)
      node_of[j] = m.node;
  }
  return node_of;
}

std::vector<int>
assignPointsToNodes(const Points& points,
                    const Points& nodes,
                    const std::vector<double>& limit,
                    double cell,
                    int threads)
{
  return nodesWithinLimits(nearestNodes(points, nodes, cell, threads), limit);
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

// The contacts of a list with repeated pairs, each pair once with its counts summed, sorted.
void
sumByPair(std::vector<NodeContact>& contacts)
{
  std::sort(contacts.begin(), contacts.end(),
            [](const NodeContact& x, const NodeContact& y) { return x.nodes < y.nodes; });
  std::size_t kept = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (kept > 0 && contacts[kept - 1].nodes == contacts[i].nodes)
      contacts[kept - 1].count += contacts[i].count;
    else
      contacts[kept++] = contacts[i];
  }
  contacts.resize(kept);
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
  int node_count = 0;
  for (const int v : node_in_order)
    node_count = std::max(node_count, v + 1);
  std::vector<std::vector<NodeContact>> per_block(static_cast<std::size_t>(blocks));
  const int nthreads = resolveThreads(threads);
  (void)nthreads;
#pragma omp parallel num_threads(nthreads) if (blocks > 1)
  {
    std::vector<UniformGrid::Run> runs;
    // A block's points are taken node by node, and each node's touching point pairs are
    // counted per other node in a dense array: where nodes stand much closer together than
    // eps (a thin wire, whose samples all become branch points at once), a point touches
    // thousands of points of hundreds of nodes, and a list of every touching pair, sorted,
    // cost many times the search itself.
    std::vector<std::pair<int, std::ptrdiff_t>> by_node; // (node, position in grid order)
    std::vector<int> count(static_cast<std::size_t>(node_count), 0);
    std::vector<int> touched;
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t blk = 0; blk < blocks; ++blk) {
      by_node.clear();
      const std::ptrdiff_t end = std::min(n, (blk + 1) * kContactBlock);
      for (std::ptrdiff_t s = blk * kContactBlock; s < end; ++s)
        if (node_in_order[static_cast<std::size_t>(s)] >= 0)
          by_node.emplace_back(node_in_order[static_cast<std::size_t>(s)], s);
      std::sort(by_node.begin(), by_node.end());
      std::vector<NodeContact>& contacts = per_block[static_cast<std::size_t>(blk)];
      for (std::size_t g = 0; g < by_node.size();) {
        const int a = by_node[g].first;
        for (; g < by_node.size() && by_node[g].first == a; ++g) {
          const std::ptrdiff_t s = by_node[g].second;
          const Eigen::Vector3d& p = points[static_cast<std::size_t>(order[static_cast<std::size_t>(s)])];
          grid.radiusRuns(p, eps, runs);
          // Each point pair once: the earlier of the two in grid order counts it, so only the
          // entries after s are read (the runs ascend: about half of them).
          const auto first = static_cast<std::uint32_t>(s + 1);
          for (const auto& run : runs)
            for (std::uint32_t t = std::max(run[0], first); t < run[1]; ++t) {
              const int b = node_in_order[t];
              if (b == a || b < 0)
                continue;
              if ((points[static_cast<std::size_t>(order[t])] - p).squaredNorm() <= eps2 &&
                  count[static_cast<std::size_t>(b)]++ == 0)
                touched.push_back(b);
            }
        }
        for (const int b : touched) {
          contacts.push_back({{std::min(a, b), std::max(a, b)}, count[static_cast<std::size_t>(b)]});
          count[static_cast<std::size_t>(b)] = 0;
        }
        touched.clear();
      }
      sumByPair(contacts);
    }
  }
  // Sum the counts of each pair over the blocks (serially: the same whatever the threads).
  std::vector<NodeContact> contacts;
  for (const auto& c : per_block)
    contacts.insert(contacts.end(), c.begin(), c.end());
  sumByPair(contacts);
  return contacts;
}

} // namespace l1skeleton
} // namespace pcl
