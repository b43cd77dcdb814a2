/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/graph/graph_cleanup.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <queue>
#include <set>
#include <tuple>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// Nodes this many hops from an end along the graph belong to its own branch tip.
constexpr int kOwnHops = 4;

double
edgeLength(const Graph& g, int a, int b)
{
  return (g.nodes[static_cast<std::size_t>(a)] - g.nodes[static_cast<std::size_t>(b)]).norm();
}

// Nodes within max_hops of start (start included).
std::set<int>
nodesWithinHops(const std::vector<std::vector<int>>& adj, int start, int max_hops)
{
  std::set<int> seen{start};
  std::vector<int> frontier{start};
  for (int hop = 0; hop < max_hops && !frontier.empty(); ++hop) {
    std::vector<int> next;
    for (const int v : frontier)
      for (const int w : adj[static_cast<std::size_t>(v)])
        if (seen.insert(w).second)
          next.push_back(w);
    frontier = std::move(next);
  }
  return seen;
}

// Shortest path length from a to b not longer than bound, skipping the direct edge a-b;
// infinity when there is none. A bounded Dijkstra: it stops as soon as the bound is passed,
// which keeps the test local to the cycle being looked at.
double
boundedPath(const Graph& g, const std::vector<std::vector<int>>& adj, int a, int b, double bound)
{
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<double> dist(g.nodes.size(), std::numeric_limits<double>::infinity());
  std::vector<int> touched;
  dist[static_cast<std::size_t>(a)] = 0.0;
  touched.push_back(a);
  queue.emplace(0.0, a);
  double found = std::numeric_limits<double>::infinity();
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > bound)
      break;
    if (d > dist[static_cast<std::size_t>(v)])
      continue;
    if (v == b) {
      found = d;
      break;
    }
    for (const int w : adj[static_cast<std::size_t>(v)]) {
      if (v == a && w == b)
        continue;
      const double nd = d + edgeLength(g, v, w);
      if (nd < dist[static_cast<std::size_t>(w)]) {
        dist[static_cast<std::size_t>(w)] = nd;
        queue.emplace(nd, w);
      }
    }
  }
  return found;
}

int
findRoot(std::vector<int>& parent, int a)
{
  while (parent[static_cast<std::size_t>(a)] != a) {
    parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    a = parent[static_cast<std::size_t>(a)];
  }
  return a;
}

double
chainLength(const Graph& g, const std::vector<int>& chain)
{
  double length = 0.0;
  for (std::size_t k = 1; k < chain.size(); ++k)
    length += edgeLength(g, chain[k - 1], chain[k]);
  return length;
}

void
removeChainEdges(Graph& g, const std::vector<int>& chain)
{
  std::set<Edge> doomed;
  for (std::size_t k = 1; k < chain.size(); ++k)
    doomed.insert({std::min(chain[k - 1], chain[k]), std::max(chain[k - 1], chain[k])});
  g.edges.erase(std::remove_if(g.edges.begin(), g.edges.end(),
                               [&](const Edge& e) { return doomed.count(e) > 0; }),
                g.edges.end());
}
} // namespace

namespace
{
struct FreeEnd
{
  int node;
  Eigen::Vector3d dir;         // unit outward direction
  double reach;                // how far it may connect
  std::set<int> own;           // its own nodes near the tip, never connected to
};

// Outward direction of an end, from a node a few hops inside its branch.
Eigen::Vector3d
outwardDirection(const Graph& g, const std::vector<std::vector<int>>& adj, int e)
{
  int prev = e, cur = adj[static_cast<std::size_t>(e)][0];
  for (int hop = 1; hop < 3 && adj[static_cast<std::size_t>(cur)].size() == 2; ++hop) {
    const auto& n = adj[static_cast<std::size_t>(cur)];
    const int next = n[0] == prev ? n[1] : n[0];
    prev = cur;
    cur = next;
  }
  const Eigen::Vector3d out = g.nodes[static_cast<std::size_t>(e)] - g.nodes[static_cast<std::size_t>(cur)];
  const double len = out.norm();
  return len > 0.0 ? Eigen::Vector3d(out / len) : Eigen::Vector3d::Zero();
}

// The point nearest (in least squares) to the rays of the ends, pulled slightly towards
// their mean so that nearly parallel rays still give a well-posed answer.
Eigen::Vector3d
meetingPoint(const Graph& g, const std::vector<FreeEnd>& ends, const std::vector<int>& members)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const int m : members)
    mean += g.nodes[static_cast<std::size_t>(ends[static_cast<std::size_t>(m)].node)];
  mean /= static_cast<double>(members.size());
  Eigen::Matrix3d a = 0.1 * Eigen::Matrix3d::Identity();
  Eigen::Vector3d b = 0.1 * mean;
  for (const int m : members) {
    const auto& e = ends[static_cast<std::size_t>(m)];
    const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - e.dir * e.dir.transpose();
    a += proj;
    b += proj * g.nodes[static_cast<std::size_t>(e.node)];
  }
  const Eigen::Vector3d p = a.ldlt().solve(b);
  // The meeting point must lie ahead of every end and within its reach; else the mean.
  for (const int m : members) {
    const auto& e = ends[static_cast<std::size_t>(m)];
    const Eigen::Vector3d v = p - g.nodes[static_cast<std::size_t>(e.node)];
    if (!p.allFinite() || v.norm() > e.reach || v.dot(e.dir) < 0.0)
      return mean;
  }
  return p;
}
} // namespace

int
joinDanglingEnds(Graph& g, NodeScales& scales, const InsideTest& inside)
{
  normalizeEdges(g);
  auto adj = adjacency(g);
  std::vector<FreeEnd> ends;
  for (std::size_t v = 0; v < g.nodes.size(); ++v) {
    if (adj[v].size() != 1)
      continue;
    FreeEnd e;
    e.node = static_cast<int>(v);
    e.dir = outwardDirection(g, adj, e.node);
    if (e.dir.isZero())
      continue;
    e.reach = std::max(scales.h[v], 2.0 * scales.radius[v]);
    e.own = nodesWithinHops(adj, e.node, kOwnHops);
    ends.push_back(std::move(e));
  }
  const auto pos = [&](int node) -> const Eigen::Vector3d& { return g.nodes[static_cast<std::size_t>(node)]; };
  const auto rad = [&](int node) { return scales.radius[static_cast<std::size_t>(node)]; };

  // 1. Ends that face each other within reach form a meeting: two ends join directly (a
  //    gap in a branch, or a loop closing), three or more meet at a new junction (the
  //    joint of Section 4.2 that the bridges did not make).
  std::vector<int> parent(ends.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t a = 0; a < ends.size(); ++a)
    for (std::size_t b = a + 1; b < ends.size(); ++b) {
      const auto& ea = ends[a];
      const auto& eb = ends[b];
      if (ea.own.count(eb.node))
        continue;
      const Eigen::Vector3d v = pos(eb.node) - pos(ea.node);
      const double d = v.norm();
      if (d > std::max(ea.reach, eb.reach) || v.dot(ea.dir) <= 0.0 || -v.dot(eb.dir) <= 0.0)
        continue;
      if (!inside.segmentInside(pos(ea.node), rad(ea.node), pos(eb.node), rad(eb.node)))
        continue;
      const int ra = findRoot(parent, static_cast<int>(a)), rb = findRoot(parent, static_cast<int>(b));
      if (ra != rb)
        parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  int added = 0;
  std::vector<char> joined(ends.size(), 0);
  for (std::size_t r = 0; r < ends.size(); ++r) {
    std::vector<int> members;
    for (std::size_t m = 0; m < ends.size(); ++m)
      if (findRoot(parent, static_cast<int>(m)) == static_cast<int>(r))
        members.push_back(static_cast<int>(m));
    if (members.size() < 2)
      continue;
    for (const int m : members)
      joined[static_cast<std::size_t>(m)] = 1;
    if (members.size() == 2) {
      g.edges.push_back({ends[static_cast<std::size_t>(members[0])].node, ends[static_cast<std::size_t>(members[1])].node});
      ++added;
      continue;
    }
    const int junction = static_cast<int>(g.nodes.size());
    g.nodes.push_back(meetingPoint(g, ends, members));
    double radius = 0.0, h = 0.0;
    for (const int m : members) {
      const int node = ends[static_cast<std::size_t>(m)].node;
      g.edges.push_back({node, junction});
      radius = std::max(radius, rad(node));
      h = std::max(h, scales.h[static_cast<std::size_t>(node)]);
      ++added;
    }
    // The new junction gets the largest scales of the ends that meet there.
    scales.radius.push_back(radius);
    scales.h.push_back(h);
  }
  adj = adjacency(g);

  // 2. A lone end links to the nearest node ahead of it: a T-junction, or the rest of the
  //    skeleton that a bridge failed to reach.
  for (std::size_t k = 0; k < ends.size(); ++k) {
    if (joined[k])
      continue;
    const auto& e = ends[k];
    int best = -1;
    double best_d = std::numeric_limits<double>::max();
    for (std::size_t c = 0; c < g.nodes.size(); ++c) {
      if (e.own.count(static_cast<int>(c)) || adj[c].empty())
        continue;
      const Eigen::Vector3d v = g.nodes[c] - pos(e.node);
      const double d = v.norm();
      if (d > e.reach || v.dot(e.dir) <= 0.0 || d >= best_d)
        continue;
      if (!inside.segmentInside(pos(e.node), rad(e.node), g.nodes[c], scales.radius[c]))
        continue;
      best = static_cast<int>(c);
      best_d = d;
    }
    if (best < 0)
      continue;
    g.edges.push_back({e.node, best});
    adj[static_cast<std::size_t>(e.node)].push_back(best);
    adj[static_cast<std::size_t>(best)].push_back(e.node);
    ++added;
  }
  normalizeEdges(g);
  return added;
}

int
removeVoidEdges(Graph& g, const NodeScales& scales, const InsideTest& inside)
{
  const std::size_t before = g.edges.size();
  g.edges.erase(std::remove_if(g.edges.begin(), g.edges.end(),
                               [&](const Edge& e) {
                                 const auto a = static_cast<std::size_t>(e[0]);
                                 const auto b = static_cast<std::size_t>(e[1]);
                                 return !inside.segmentInside(g.nodes[a], scales.radius[a],
                                                              g.nodes[b], scales.radius[b]);
                               }),
                g.edges.end());
  return static_cast<int>(before - g.edges.size());
}

int
removeShortCycles(Graph& g, const NodeScales& scales, double factor)
{
  normalizeEdges(g);
  std::vector<Edge> order = g.edges;
  // Longest first: the long edge of a short cycle is the shortcut that made it.
  std::stable_sort(order.begin(), order.end(), [&](const Edge& a, const Edge& b) {
    return edgeLength(g, a[0], a[1]) > edgeLength(g, b[0], b[1]);
  });
  auto adj = adjacency(g);
  std::set<Edge> removed;
  for (const auto& e : order) {
    const double r = std::max(scales.radius[static_cast<std::size_t>(e[0])],
                              scales.radius[static_cast<std::size_t>(e[1])]);
    const double length = edgeLength(g, e[0], e[1]);
    const double bound = factor * r - length;
    if (bound <= 0.0)
      continue;
    if (boundedPath(g, adj, e[0], e[1], bound) <= bound) {
      removed.insert(e);
      auto& a0 = adj[static_cast<std::size_t>(e[0])];
      auto& a1 = adj[static_cast<std::size_t>(e[1])];
      a0.erase(std::remove(a0.begin(), a0.end(), e[1]), a0.end());
      a1.erase(std::remove(a1.begin(), a1.end(), e[0]), a1.end());
    }
  }
  g.edges.erase(std::remove_if(g.edges.begin(), g.edges.end(),
                               [&](const Edge& e) { return removed.count(e) > 0; }),
                g.edges.end());
  return static_cast<int>(removed.size());
}

int
pruneShortSpurs(Graph& g, const NodeScales& scales, double factor)
{
  int pruned = 0;
  // Pruning can turn a junction into an interior node and expose new spurs: a few rounds.
  for (int round = 0; round < 3; ++round) {
    const auto degree = nodeDegrees(g);
    const BranchChains branches = decomposeBranches(g);
    std::vector<std::vector<int>> doomed;
    for (std::size_t b = 0; b < branches.chains.size(); ++b) {
      const auto& chain = branches.chains[b];
      if (branches.closed[b] || chain.size() < 2)
        continue;
      const int d0 = degree[static_cast<std::size_t>(chain.front())];
      const int d1 = degree[static_cast<std::size_t>(chain.back())];
      if (!((d0 == 1 && d1 >= 3) || (d1 == 1 && d0 >= 3)))
        continue;
      const auto junction = static_cast<std::size_t>(d0 >= 3 ? chain.front() : chain.back());
      const auto tip = static_cast<std::size_t>(d0 >= 3 ? chain.back() : chain.front());
      // A spur shorter than half the neighbourhood its tip formed in is not resolved at that
      // scale; the radius alone underestimates where one side of a tube is missing.
      const double limit = std::max(factor * scales.radius[junction], 0.5 * scales.h[tip]);
      if (chainLength(g, chain) < limit)
        doomed.push_back(chain);
    }
    if (doomed.empty())
      break;
    for (const auto& chain : doomed)
      removeChainEdges(g, chain);
    pruned += static_cast<int>(doomed.size());
  }
  return pruned;
}

int
mergeCloseJunctions(Graph& g, const NodeScales& scales)
{
  int merges = 0;
  for (int round = 0; round < 8; ++round) {
    const auto degree = nodeDegrees(g);
    const BranchChains branches = decomposeBranches(g);
    bool merged = false;
    for (std::size_t b = 0; b < branches.chains.size() && !merged; ++b) {
      const auto& chain = branches.chains[b];
      if (branches.closed[b] || chain.size() < 2 || chain.front() == chain.back())
        continue;
      const auto a = static_cast<std::size_t>(chain.front());
      const auto z = static_cast<std::size_t>(chain.back());
      if (degree[a] < 3 || degree[z] < 3)
        continue;
      if (chainLength(g, chain) >= std::max(scales.radius[a], scales.radius[z]))
        continue;
      // Everything on the chain collapses into the lower-index junction.
      const int keep = static_cast<int>(std::min(a, z));
      g.nodes[static_cast<std::size_t>(keep)] = 0.5 * (g.nodes[a] + g.nodes[z]);
      const std::set<int> gone(chain.begin(), chain.end());
      for (auto& e : g.edges)
        for (auto& v : e)
          if (v != keep && gone.count(v))
            v = keep;
      normalizeEdges(g);
      merged = true;
      ++merges;
    }
    if (!merged)
      break;
  }
  return merges;
}

int
connectComponents(Graph& g, const NodeScales& scales, const InsideTest& inside)
{
  std::vector<int> component;
  const int count = connectedComponents(g, component);
  if (count <= 1)
    return 0;
  double h_max = 0.0;
  for (std::size_t i = 0; i < g.nodes.size(); ++i)
    h_max = std::max(h_max, scales.h[i]);
  if (!(h_max > 0.0))
    return 0;
  UniformGrid grid;
  grid.build(g.nodes, 2.0 * h_max);
  std::vector<std::tuple<double, int, int>> pairs;
  std::vector<int> idx;
  std::vector<double> d2;
  for (std::size_t a = 0; a < g.nodes.size(); ++a) {
    grid.radiusSearch(g.nodes[a], 2.0 * h_max, idx, d2);
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const auto b = static_cast<std::size_t>(idx[k]);
      if (b <= a || component[a] == component[b])
        continue;
      const double reach = 2.0 * std::max(scales.h[a], scales.h[b]);
      if (d2[k] <= reach * reach)
        pairs.emplace_back(std::sqrt(d2[k]), static_cast<int>(a), static_cast<int>(b));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> parent(static_cast<std::size_t>(count));
  std::iota(parent.begin(), parent.end(), 0);
  int added = 0;
  for (const auto& [d, a, b] : pairs) {
    (void)d;
    const int ra = findRoot(parent, component[static_cast<std::size_t>(a)]);
    const int rb = findRoot(parent, component[static_cast<std::size_t>(b)]);
    if (ra == rb)
      continue;
    if (!inside.segmentInside(g.nodes[static_cast<std::size_t>(a)], scales.radius[static_cast<std::size_t>(a)],
                              g.nodes[static_cast<std::size_t>(b)], scales.radius[static_cast<std::size_t>(b)]))
      continue;
    parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    g.edges.push_back({a, b});
    ++added;
  }
  normalizeEdges(g);
  return added;
}

int
dropSmallComponents(Graph& g, int min_nodes)
{
  std::vector<int> component;
  const int count = connectedComponents(g, component);
  if (count <= 1)
    return 0;
  std::vector<int> size(static_cast<std::size_t>(count), 0);
  for (const int c : component)
    ++size[static_cast<std::size_t>(c)];
  const int largest = *std::max_element(size.begin(), size.end());
  std::vector<char> keep(g.nodes.size(), 1);
  int dropped = 0;
  for (int c = 0; c < count; ++c)
    if (size[static_cast<std::size_t>(c)] < min_nodes && size[static_cast<std::size_t>(c)] < largest)
      ++dropped;
  if (dropped == 0)
    return 0;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const int s = size[static_cast<std::size_t>(component[i])];
    if (s < min_nodes && s < largest)
      keep[i] = 0;
  }
  // Dropped nodes lose their edges but keep their index, as every other clean-up does.
  g.edges.erase(std::remove_if(g.edges.begin(), g.edges.end(),
                               [&](const Edge& e) { return !keep[static_cast<std::size_t>(e[0])]; }),
                g.edges.end());
  return dropped;
}

} // namespace l1skeleton
} // namespace pcl
