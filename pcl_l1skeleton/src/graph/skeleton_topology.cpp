/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

#include <algorithm>

namespace pcl
{
namespace l1skeleton
{
std::vector<int>
nodeDegrees(const Graph& graph)
{
  std::vector<int> degree(graph.nodes.size(), 0);
  for (const auto& e : graph.edges) {
    ++degree[static_cast<std::size_t>(e[0])];
    ++degree[static_cast<std::size_t>(e[1])];
  }
  return degree;
}

std::vector<std::vector<int>>
adjacency(const Graph& graph)
{
  std::vector<std::vector<int>> adj(graph.nodes.size());
  for (const auto& e : graph.edges) {
    adj[static_cast<std::size_t>(e[0])].push_back(e[1]);
    adj[static_cast<std::size_t>(e[1])].push_back(e[0]);
  }
  for (auto& a : adj)
    std::sort(a.begin(), a.end());
  return adj;
}

int
connectedComponents(const Graph& graph, std::vector<int>& component)
{
  using G = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  G g(graph.nodes.size());
  for (const auto& e : graph.edges)
    boost::add_edge(static_cast<std::size_t>(e[0]), static_cast<std::size_t>(e[1]), g);
  component.assign(graph.nodes.size(), 0);
  if (graph.nodes.empty())
    return 0;
  return static_cast<int>(boost::connected_components(g, component.data()));
}

int
independentLoops(const Graph& graph)
{
  std::vector<int> component;
  const int c = connectedComponents(graph, component);
  return static_cast<int>(graph.edges.size()) - static_cast<int>(graph.nodes.size()) + c;
}

BranchChains
decomposeBranches(const Graph& graph)
{
  BranchChains result;
  const auto adj = adjacency(graph);
  const std::size_t n = graph.nodes.size();
  // Every edge belongs to exactly one chain: walk each unvisited edge from a non-degree-2
  // node until the next non-degree-2 node.
  std::vector<std::vector<char>> used(n);
  for (std::size_t i = 0; i < n; ++i)
    used[i].assign(adj[i].size(), 0);
  const auto markUsed = [&](int a, int b) {
    const auto& na = adj[static_cast<std::size_t>(a)];
    for (std::size_t k = 0; k < na.size(); ++k)
      if (na[k] == b && !used[static_cast<std::size_t>(a)][k]) {
        used[static_cast<std::size_t>(a)][k] = 1;
        break;
      }
    const auto& nb = adj[static_cast<std::size_t>(b)];
    for (std::size_t k = 0; k < nb.size(); ++k)
      if (nb[k] == a && !used[static_cast<std::size_t>(b)][k]) {
        used[static_cast<std::size_t>(b)][k] = 1;
        break;
      }
  };
  const auto nextUnused = [&](int a) -> int {
    const auto& na = adj[static_cast<std::size_t>(a)];
    for (std::size_t k = 0; k < na.size(); ++k)
      if (!used[static_cast<std::size_t>(a)][k])
        return na[k];
    return -1;
  };
  const auto walk = [&](int start, int first) {
    std::vector<int> chain{start};
    int prev = start, cur = first;
    markUsed(prev, cur);
    while (adj[static_cast<std::size_t>(cur)].size() == 2 && cur != start) {
      chain.push_back(cur);
      const int next = nextUnused(cur);
      if (next < 0)
        break;
      markUsed(cur, next);
      prev = cur;
      cur = next;
    }
    (void)prev;
    chain.push_back(cur);
    return chain;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (adj[i].size() == 2)
      continue;
    for (int next = nextUnused(static_cast<int>(i)); next >= 0; next = nextUnused(static_cast<int>(i))) {
      result.chains.push_back(walk(static_cast<int>(i), next));
      result.closed.push_back(0);
    }
  }
  // What is left are loops of degree-2 nodes only.
  for (std::size_t i = 0; i < n; ++i) {
    const int next = nextUnused(static_cast<int>(i));
    if (next < 0)
      continue;
    std::vector<int> chain = walk(static_cast<int>(i), next);
    chain.pop_back(); // the walk returns to i
    result.chains.push_back(chain);
    result.closed.push_back(1);
  }
  return result;
}

int
classifyNodes(const Graph& graph, std::vector<SkeletonNodeType>& type, std::vector<int>& branch)
{
  const auto degree = nodeDegrees(graph);
  const std::size_t n = graph.nodes.size();
  type.assign(n, SkeletonNodeType::Isolated);
  branch.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    type[i] = degree[i] == 0   ? SkeletonNodeType::Isolated
              : degree[i] == 1 ? SkeletonNodeType::End
              : degree[i] == 2 ? SkeletonNodeType::Interior
                               : SkeletonNodeType::Junction;
  const BranchChains chains = decomposeBranches(graph);
  for (std::size_t b = 0; b < chains.chains.size(); ++b)
    for (const int v : chains.chains[b])
      if (type[static_cast<std::size_t>(v)] != SkeletonNodeType::Junction)
        branch[static_cast<std::size_t>(v)] = static_cast<int>(b);
  return static_cast<int>(chains.chains.size());
}

void
normalizeEdges(Graph& graph)
{
  std::vector<Edge> edges;
  edges.reserve(graph.edges.size());
  for (const auto& e : graph.edges)
    if (e[0] != e[1])
      edges.push_back({std::min(e[0], e[1]), std::max(e[0], e[1])});
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  graph.edges = std::move(edges);
}

Graph
keepNodes(const Graph& graph, const std::vector<char>& keep, std::vector<int>* old_to_new)
{
  Graph out;
  std::vector<int> map(graph.nodes.size(), -1);
  for (std::size_t i = 0; i < graph.nodes.size(); ++i)
    if (keep[i]) {
      map[i] = static_cast<int>(out.nodes.size());
      out.nodes.push_back(graph.nodes[i]);
    }
  for (const auto& e : graph.edges) {
    const int a = map[static_cast<std::size_t>(e[0])], b = map[static_cast<std::size_t>(e[1])];
    if (a >= 0 && b >= 0)
      out.edges.push_back({a, b});
  }
  normalizeEdges(out);
  if (old_to_new)
    *old_to_new = std::move(map);
  return out;
}

} // namespace l1skeleton
} // namespace pcl
