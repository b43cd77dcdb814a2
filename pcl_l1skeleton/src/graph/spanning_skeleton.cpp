/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/facing_ends.h>
#include <pcl_l1skeleton/graph/forest_paths.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/spanning_skeleton.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>

#include <algorithm>
#include <limits>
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
  const double bound = holeBound(nodes, a, b, scale_a, scale_b, loop_factor);
  return boundedPathLength(nodes, adj, a, b, bound, false) > bound;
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

  using G = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                  boost::property<boost::edge_weight_t, double, boost::property<boost::edge_index_t, std::size_t>>>;
  G g(nodes.size());
  for (std::size_t k = 0; k < all.edges.size(); ++k) {
    const auto& e = all.edges[k];
    boost::add_edge(static_cast<std::size_t>(e[0]), static_cast<std::size_t>(e[1]),
                    G::edge_property_type(length(e), k), g);
  }
  std::vector<boost::graph_traits<G>::edge_descriptor> tree;
  boost::kruskal_minimum_spanning_tree(g, std::back_inserter(tree));
  std::vector<char> in_tree(all.edges.size(), 0);
  const auto index = boost::get(boost::edge_index, g);
  for (const auto& e : tree)
    in_tree[boost::get(index, e)] = 1;

  Graph chosen;
  chosen.nodes = nodes;
  for (std::size_t k = 0; k < all.edges.size(); ++k)
    if (in_tree[k])
      chosen.edges.push_back(all.edges[k]);
  auto adj = adjacency(chosen);
  const ForestPaths forest(nodes, adj);

  // Holes: the left-out candidates, shortest first, each kept only when the forest (with
  // the holes closed so far) has no path between its ends shorter than the hole bound.
  // Closed holes only add ways round, so a forest path within the bound (with its rounding)
  // settles it without a search.
  std::vector<std::size_t> rest;
  for (std::size_t k = 0; k < all.edges.size(); ++k)
    if (!in_tree[k])
      rest.push_back(k);
  std::stable_sort(rest.begin(), rest.end(),
                   [&](std::size_t a, std::size_t b) { return length(all.edges[a]) < length(all.edges[b]); });
  for (const std::size_t k : rest) {
    const auto& e = all.edges[k];
    const auto a = static_cast<std::size_t>(e[0]), b = static_cast<std::size_t>(e[1]);
    if (forest.length(e[0], e[1]) + forest.errorBound(e[0], e[1]) <=
        holeBound(nodes, e[0], e[1], scale[a], scale[b], loop_factor))
      continue;
    if (!closesHole(nodes, adj, e[0], e[1], scale[a], scale[b], loop_factor))
      continue;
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
