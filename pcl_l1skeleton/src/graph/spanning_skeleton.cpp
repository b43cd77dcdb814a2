/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/facing_ends.h>
#include <pcl_l1skeleton/graph/forest_paths.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/spanning_skeleton.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// An edge closes a hole only when the forest's way round is more than this many times as long
// as the edge: the gap that tracing leaves in a ring or a cell is a small part of it, whereas
// a chord across the knot of branches at a junction is a third of its triangle or more.
constexpr double kHolePathToEdgeRatio = 4.0;

// The length a path between a and b must pass for a new edge a-b to close a hole.
double
holeBound(const Points& nodes, int a, int b, double scale_a, double scale_b, double loop_factor)
{
  const double edge =
      (nodes[static_cast<std::size_t>(a)] - nodes[static_cast<std::size_t>(b)]).norm();
  return std::max(loop_factor * std::max(scale_a, scale_b), kHolePathToEdgeRatio * edge);
}

// closesHole's rule for a bound already computed: no path between a and b within it.
bool
noPathWithin(const Points& nodes,
             const std::vector<std::vector<int>>& adj,
             int a,
             int b,
             double bound)
{
  return boundedPathLength(nodes, adj, a, b, bound, false) > bound;
}
} // namespace

bool
closesHole(const Points& nodes,
           const std::vector<std::vector<int>>& adj,
           int a,
           int b,
           double scale_a,
           double scale_b,
           double loop_factor)
{
  return noPathWithin(nodes, adj, a, b, holeBound(nodes, a, b, scale_a, scale_b, loop_factor));
}

double
boundedPathLength(const Points& nodes,
                  const std::vector<std::vector<int>>& adj,
                  int a,
                  int b,
                  double bound,
                  bool skip_direct)
{
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::unordered_map<int, double> dist; // sparse: only the nodes reached
  const auto lookup = [&](int v) -> double {
    const auto it = dist.find(v);
    return it == dist.end() ? std::numeric_limits<double>::infinity() : it->second;
  };
  const auto store = [&](int v, double d) { dist[v] = d; };
  store(a, 0.0);
  queue.emplace(0.0, a);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > bound)
      break;
    if (d > lookup(v))
      continue;
    if (v == b)
      return d;
    for (const int w : adj[static_cast<std::size_t>(v)]) {
      if (skip_direct && ((v == a && w == b) || (v == b && w == a)))
        continue;
      const double nd = d + (nodes[static_cast<std::size_t>(v)] - nodes[static_cast<std::size_t>(w)]).norm();
      if (nd <= bound && nd < lookup(w)) {
        store(w, nd);
        queue.emplace(nd, w);
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

std::vector<Edge>
spanningSkeleton(const Points& nodes,
                 const std::vector<Edge>& candidates,
                 const std::vector<double>& scale,
                 double loop_factor,
                 const std::function<bool(int, int)>& segment_inside)
{
  Graph all;
  all.nodes = nodes;
  all.edges = candidates;
  normalizeEdges(all);
  const auto length = [&](const Edge& e) {
    return (nodes[static_cast<std::size_t>(e[0])] - nodes[static_cast<std::size_t>(e[1])]).norm();
  };

  // Kruskal's minimum spanning forest: the candidates by length, ties in their (sorted)
  // order, each kept when it joins two trees. Two arrays per candidate, where a Boost
  // graph held about a hundred bytes per edge: a thin wire of 1M points has 15M candidates.
  std::vector<double> lengths(all.edges.size());
  for (std::size_t k = 0; k < all.edges.size(); ++k)
    lengths[k] = length(all.edges[k]);
  std::vector<std::size_t> by_length(all.edges.size());
  std::iota(by_length.begin(), by_length.end(), std::size_t{0});
  std::stable_sort(by_length.begin(), by_length.end(),
                   [&](std::size_t x, std::size_t y) { return lengths[x] < lengths[y]; });
  std::vector<double>().swap(lengths);
  std::vector<int> tree_of(nodes.size());
  std::iota(tree_of.begin(), tree_of.end(), 0);
  Graph chosen;
  chosen.nodes = nodes;
  std::vector<std::size_t> rest; // the left-out candidates, shortest first
  for (const std::size_t k : by_length) {
    const int ra = unionFindRoot(tree_of, all.edges[k][0]);
    const int rb = unionFindRoot(tree_of, all.edges[k][1]);
    if (ra == rb) {
      rest.push_back(k);
      continue;
    }
    tree_of[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    chosen.edges.push_back(all.edges[k]);
  }
  std::vector<std::size_t>().swap(by_length);
  auto adj = adjacency(chosen); // sorted lists: the searches do not see the forest's order
  const ForestPaths forest(nodes, adj);

  // Holes: the left-out candidates, shortest first, each kept only when the forest (with
  // the holes closed so far) has no path between its ends shorter than the hole bound.
  // Closed holes only add ways round, so a forest path within the bound (with its rounding)
  // settles it without a search.
  for (const std::size_t k : rest) {
    const auto& e = all.edges[k];
    const auto a = static_cast<std::size_t>(e[0]), b = static_cast<std::size_t>(e[1]);
    const double bound = holeBound(nodes, e[0], e[1], scale[a], scale[b], loop_factor);
    if (forest.length(e[0], e[1]) + forest.errorBound(e[0], e[1]) <= bound ||
        !noPathWithin(nodes, adj, e[0], e[1], bound))
      continue; // not a hole (closesHole, with the forest's shortcut first)
    if (segment_inside && !segment_inside(e[0], e[1]) &&
        !continuesFreeEnd(chosen, adj, e[0], nodes[b], scale[a]) &&
        !continuesFreeEnd(chosen, adj, e[1], nodes[a], scale[b]))
      continue;
    chosen.edges.push_back(e);
    adj[a].push_back(e[1]);
    adj[b].push_back(e[0]);
  }
  normalizeEdges(chosen);
  return chosen.edges;
}

} // namespace l1skeleton
} // namespace pcl
