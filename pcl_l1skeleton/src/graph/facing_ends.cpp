/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/facing_ends.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/spanning_skeleton.h>

#include <algorithm>
#include <numeric>
#include <tuple>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// cos(70 degrees): the largest angle between a gap and the outward direction of an end it
// continues.
constexpr double kMinFacingCos = 0.342;
// Reach of a join, in units of the larger h of the two ends (that of connectComponents).
constexpr double kReachFactor = 2.0;
} // namespace

Eigen::Vector3d
freeEndDirection(const Graph& g, const std::vector<std::vector<int>>& adj, int a, double span)
{
  int previous = -1, current = a;
  double walked = 0.0;
  while (walked < span) {
    const auto& next_nodes = adj[static_cast<std::size_t>(current)];
    // Walk on through nodes of degree 2 only: at a junction or another end the branch stops.
    if (current != a && next_nodes.size() != 2)
      break;
    int next = -1;
    for (const int w : next_nodes)
      if (w != previous) {
        next = w;
        break;
      }
    if (next < 0)
      break;
    walked += (g.nodes[static_cast<std::size_t>(next)] - g.nodes[static_cast<std::size_t>(current)])
                  .norm();
    previous = current;
    current = next;
  }
  const Eigen::Vector3d d =
      g.nodes[static_cast<std::size_t>(a)] - g.nodes[static_cast<std::size_t>(current)];
  const double length = d.norm();
  return length > 0.0 ? Eigen::Vector3d(d / length) : Eigen::Vector3d::Zero();
}

bool
continuesFreeEnd(const Graph& g,
                 const std::vector<std::vector<int>>& adj,
                 int a,
                 const Eigen::Vector3d& to,
                 double span)
{
  if (adj[static_cast<std::size_t>(a)].size() != 1)
    return false;
  const Eigen::Vector3d gap = to - g.nodes[static_cast<std::size_t>(a)];
  const double d = gap.norm();
  return d > 0.0 && freeEndDirection(g, adj, a, span).dot(gap) >= kMinFacingCos * d;
}

int
joinFacingEnds(Graph& g, const NodeScales& scales, double loop_factor)
{
  std::vector<int> component;
  const int count = connectedComponents(g, component);
  std::vector<std::vector<int>> adj = adjacency(g);
  std::vector<int> ends;
  for (std::size_t v = 0; v < g.nodes.size(); ++v)
    if (adj[v].size() == 1)
      ends.push_back(static_cast<int>(v));
  // Free ends are few (a handful per branch): all pairs are cheap.
  std::vector<std::tuple<double, int, int>> pairs;
  for (std::size_t i = 0; i < ends.size(); ++i)
    for (std::size_t j = i + 1; j < ends.size(); ++j) {
      const auto a = static_cast<std::size_t>(ends[i]), b = static_cast<std::size_t>(ends[j]);
      const double d = (g.nodes[b] - g.nodes[a]).norm();
      if (d > kReachFactor * std::max(scales.h[a], scales.h[b]))
        continue;
      if (!continuesFreeEnd(g, adj, ends[i], g.nodes[b], holeScale(scales, a)) ||
          !continuesFreeEnd(g, adj, ends[j], g.nodes[a], holeScale(scales, b)))
        continue;
      pairs.emplace_back(d, ends[i], ends[j]);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> parent(static_cast<std::size_t>(count));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> joined(g.nodes.size(), 0);
  int added = 0;
  for (const auto& [d, a, b] : pairs) {
    (void)d;
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    if (joined[ua] || joined[ub])
      continue;
    const int ra = unionFindRoot(parent, component[ua]);
    const int rb = unionFindRoot(parent, component[ub]);
    // Within one piece the join closes a cycle: kept only when it is a hole of the shape
    // (a ring whose scan has a gap), not a knot.
    if (ra == rb && !closesHole(g.nodes, adj, a, b, holeScale(scales, ua), holeScale(scales, ub),
                                loop_factor))
      continue;
    parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    g.edges.push_back({a, b});
    adj[ua].push_back(b);
    adj[ub].push_back(a);
    joined[ua] = joined[ub] = 1;
    ++added;
  }
  normalizeEdges(g);
  return added;
}

int
joinTipsTouchingBranches(Graph& g, const NodeScales& scales, double loop_factor)
{
  std::vector<int> component;
  connectedComponents(g, component);
  const std::vector<std::vector<int>> adj = adjacency(g);
  // Ends are few and so are nodes (a few per radius of branch): all pairs are cheap.
  std::vector<std::tuple<double, int, int>> touches;
  for (std::size_t a = 0; a < g.nodes.size(); ++a) {
    if (adj[a].size() != 1)
      continue;
    for (std::size_t v = 0; v < g.nodes.size(); ++v) {
      if (v == a || static_cast<int>(v) == adj[a][0])
        continue;
      const double d = (g.nodes[v] - g.nodes[a]).norm();
      if (d > std::max(scales.radius[a], scales.radius[v]))
        continue;
      // Within one piece the merge closes a cycle: only a hole of the shape, not the end's
      // own branch bending back.
      if (component[a] == component[v] &&
          !closesHole(g.nodes, adj, static_cast<int>(a), static_cast<int>(v), holeScale(scales, a),
                      holeScale(scales, v), loop_factor))
        continue;
      touches.emplace_back(d, static_cast<int>(a), static_cast<int>(v));
    }
  }
  std::sort(touches.begin(), touches.end());
  // Each end merges once, into the nearest node it touches; a node an end merged into is not
  // itself merged away afterwards (ends touching each other merge once).
  std::vector<int> into(g.nodes.size(), -1);
  std::vector<char> target(g.nodes.size(), 0);
  int merged = 0;
  for (const auto& [d, a, v] : touches) {
    (void)d;
    const auto ua = static_cast<std::size_t>(a), uv = static_cast<std::size_t>(v);
    if (into[ua] >= 0 || target[ua] || into[uv] >= 0)
      continue;
    into[ua] = v;
    target[uv] = 1;
    ++merged;
  }
  if (merged == 0)
    return 0;
  for (auto& e : g.edges)
    for (auto& v : e)
      if (into[static_cast<std::size_t>(v)] >= 0)
        v = into[static_cast<std::size_t>(v)];
  normalizeEdges(g);
  return merged;
}

} // namespace l1skeleton
} // namespace pcl
