/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/forest_paths.h>

#include <algorithm>
#include <limits>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
ForestPaths::ForestPaths(const Points& nodes, const std::vector<std::vector<int>>& adj)
{
  const std::size_t n = nodes.size();
  tree_.assign(n, -1);
  depth_.assign(n, 0);
  from_root_.assign(n, 0.0);
  std::vector<int> parent(n, -1);
  // Breadth first from the lowest unvisited node: the same rooting for the same forest.
  std::vector<int> queue;
  queue.reserve(n);
  int trees = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (tree_[r] >= 0)
      continue;
    tree_[r] = trees;
    parent[r] = static_cast<int>(r);
    queue.assign(1, static_cast<int>(r));
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const auto v = static_cast<std::size_t>(queue[head]);
      for (const int w : adj[v]) {
        const auto wi = static_cast<std::size_t>(w);
        if (tree_[wi] >= 0)
          continue; // the parent (a forest has no other visited neighbour)
        tree_[wi] = trees;
        parent[wi] = static_cast<int>(v);
        depth_[wi] = depth_[v] + 1;
        from_root_[wi] = from_root_[v] + (nodes[wi] - nodes[v]).norm();
        queue.push_back(w);
      }
    }
    ++trees;
  }
  int max_depth = 0;
  for (const int d : depth_)
    max_depth = std::max(max_depth, d);
  int levels = 1;
  while ((1 << levels) <= max_depth)
    ++levels;
  up_.assign(static_cast<std::size_t>(levels), {});
  up_[0] = std::move(parent);
  for (std::size_t k = 1; k < up_.size(); ++k) {
    up_[k].resize(n);
    for (std::size_t v = 0; v < n; ++v)
      up_[k][v] = up_[k - 1][static_cast<std::size_t>(up_[k - 1][v])];
  }
}

int
ForestPaths::commonAncestor(int a, int b) const
{
  if (depth_[static_cast<std::size_t>(a)] < depth_[static_cast<std::size_t>(b)])
    std::swap(a, b);
  int lift = depth_[static_cast<std::size_t>(a)] - depth_[static_cast<std::size_t>(b)];
  for (std::size_t k = 0; lift > 0; ++k, lift >>= 1)
    if (lift & 1)
      a = up_[k][static_cast<std::size_t>(a)];
  if (a == b)
    return a;
  for (std::size_t k = up_.size(); k-- > 0;) {
    const int ua = up_[k][static_cast<std::size_t>(a)], ub = up_[k][static_cast<std::size_t>(b)];
    if (ua != ub) {
      a = ua;
      b = ub;
    }
  }
  return up_[0][static_cast<std::size_t>(a)];
}

double
ForestPaths::length(int a, int b) const
{
  if (tree_[static_cast<std::size_t>(a)] != tree_[static_cast<std::size_t>(b)])
    return std::numeric_limits<double>::infinity();
  const int c = commonAncestor(a, b);
  return from_root_[static_cast<std::size_t>(a)] + from_root_[static_cast<std::size_t>(b)] -
         2.0 * from_root_[static_cast<std::size_t>(c)];
}

double
ForestPaths::errorBound(int a, int b) const
{
  const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
  const double edges = depth_[ia] + depth_[ib] + 2.0;
  return 4.0 * std::numeric_limits<double>::epsilon() * edges * (from_root_[ia] + from_root_[ib]);
}

} // namespace l1skeleton
} // namespace pcl
