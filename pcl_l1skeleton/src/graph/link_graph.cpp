/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/link_graph.h>

#include <algorithm>

namespace pcl
{
namespace l1skeleton
{
namespace
{
void
insertSorted(std::vector<int>& v, int x)
{
  const auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.end() || *it != x)
    v.insert(it, x);
}

void
eraseSorted(std::vector<int>& v, int x)
{
  const auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it != v.end() && *it == x)
    v.erase(it);
}
} // namespace

void
LinkGraph::link(int a, int b)
{
  if (a == b)
    return;
  insertSorted(adjacency_[static_cast<std::size_t>(a)], b);
  insertSorted(adjacency_[static_cast<std::size_t>(b)], a);
}

void
LinkGraph::unlink(int a, int b)
{
  eraseSorted(adjacency_[static_cast<std::size_t>(a)], b);
  eraseSorted(adjacency_[static_cast<std::size_t>(b)], a);
}

bool
LinkGraph::linked(int a, int b) const
{
  const auto& v = adjacency_[static_cast<std::size_t>(a)];
  return std::binary_search(v.begin(), v.end(), b);
}

void
LinkGraph::absorb(int from, int into)
{
  if (from == into)
    return;
  const std::vector<int> old = adjacency_[static_cast<std::size_t>(from)];
  for (const int n : old) {
    unlink(from, n);
    link(into, n);
  }
}

std::vector<Edge>
LinkGraph::edges() const
{
  std::vector<Edge> result;
  for (std::size_t a = 0; a < adjacency_.size(); ++a)
    for (const int b : adjacency_[a])
      if (static_cast<int>(a) < b)
        result.push_back({static_cast<int>(a), b});
  return result;
}

} // namespace l1skeleton
} // namespace pcl
