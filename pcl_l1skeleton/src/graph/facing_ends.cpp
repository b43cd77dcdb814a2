/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/graph/branch_walk.h>
#include <pcl_l1skeleton/graph/facing_ends.h>
#include <pcl_l1skeleton/graph/piece_joins.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/spanning_skeleton.h>
#include <pcl_l1skeleton/graph/straight_chain.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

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
// A branch hugs another where its nodes are within this many times the reach of a touch from
// the other's nodes: inside the same tube, on either side of its axis.
constexpr double kHugFactor = 1.5;
} // namespace

Eigen::Vector3d
freeEndDirection(const Graph& g, const std::vector<std::vector<int>>& adj, int a, double span)
{
  if (adj[static_cast<std::size_t>(a)].empty())
    return Eigen::Vector3d::Zero();
  const BranchWalk w = walkBranch(g, adj, a, adj[static_cast<std::size_t>(a)][0], span);
  const Eigen::Vector3d d =
      g.nodes[static_cast<std::size_t>(a)] - g.nodes[static_cast<std::size_t>(w.nodes.back())];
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
joinFacingEnds(Graph& g, const NodeScales& scales, double loop_factor, std::vector<Edge>* joins)
{
  if (joins)
    joins->clear();
  normalizeEdges(g); // ends are nodes of degree 1: no doubled edge may hide one
  PieceJoins pieces(g);
  const std::vector<std::vector<int>>& adj = pieces.adjacency();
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
  std::vector<char> joined(g.nodes.size(), 0);
  int added = 0;
  for (const auto& [d, a, b] : pairs) {
    (void)d;
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    if (joined[ua] || joined[ub])
      continue;
    // Within one piece the join closes a cycle: kept only when it is a hole of the shape
    // (a ring whose scan has a gap), not a knot.
    if (pieces.samePiece(a, b) &&
        !closesHole(g.nodes, adj, a, b, holeScale(scales, ua), holeScale(scales, ub), loop_factor))
      continue;
    pieces.join(g, a, b);
    joined[ua] = joined[ub] = 1;
    if (joins)
      joins->push_back({std::min(a, b), std::max(a, b)});
    ++added;
  }
  normalizeEdges(g);
  return added;
}

int
joinFacingPieces(Graph& g, std::vector<double>& radius, double h, double spacing)
{
  if (!(h > 0.0) || !(spacing > 0.0) || radius.size() != g.nodes.size())
    return 0;
  // One piece: nothing to join. Checked here because with the infinite loop factor below,
  // every pair of facing ends of one piece would search the whole graph for a way round.
  std::vector<int> component;
  if (connectedComponents(g, component) < 2)
    return 0;
  NodeScales scales;
  scales.radius = radius;
  scales.h.assign(g.nodes.size(), h);
  // An infinite loop factor makes no cycle a hole: only pieces are joined.
  std::vector<Edge> joins;
  const int added = joinFacingEnds(g, scales, std::numeric_limits<double>::infinity(), &joins);
  if (added == 0)
    return 0;
  std::sort(joins.begin(), joins.end()); // replaced by chains below
  const std::vector<Edge> edges = std::move(g.edges);
  g.edges.clear();
  for (const Edge& e : edges) {
    if (!std::binary_search(joins.begin(), joins.end(), e)) {
      g.edges.push_back(e);
      continue;
    }
    const auto a = static_cast<std::size_t>(e[0]), b = static_cast<std::size_t>(e[1]);
    const Eigen::Vector3d pa = g.nodes[a], pb = g.nodes[b];
    const double ra = radius[a], rb = radius[b];
    const int segments = std::max(1, static_cast<int>(std::ceil((pb - pa).norm() / spacing)));
    const int last = layChainInnerNodes(g, radius, e[0], pa, ra, pb, rb, segments);
    g.edges.push_back({last, e[1]});
  }
  normalizeEdges(g);
  return added;
}

int
joinEndsToBranches(Graph& g, const NodeScales& scales, const InsideTest& inside, double loop_factor)
{
  PieceJoins pieces(g);
  const std::vector<std::vector<int>>& adj = pieces.adjacency();
  double h_max = 0.0;
  for (const double h : scales.h)
    h_max = std::max(h_max, h);
  if (!(h_max > 0.0) || !std::isfinite(h_max))
    return 0;
  UniformGrid grid;
  grid.build(g.nodes, kReachFactor * h_max);
  std::vector<int> idx;
  std::vector<double> d2;
  // Every free end with every node ahead of it within reach; tried nearest first, so that
  // an end joins the first tube it runs into.
  std::vector<std::tuple<double, int, int>> pairs;
  for (std::size_t a = 0; a < g.nodes.size(); ++a) {
    if (adj[a].size() != 1)
      continue;
    grid.radiusSearch(g.nodes[a], kReachFactor * h_max, idx, d2);
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const auto v = static_cast<std::size_t>(idx[k]);
      if (v == a || adj[v].empty())
        continue;
      const double d = std::sqrt(d2[k]);
      if (d > kReachFactor * std::max(scales.h[a], scales.h[v]))
        continue;
      if (!continuesFreeEnd(g, adj, static_cast<int>(a), g.nodes[v], holeScale(scales, a)))
        continue;
      pairs.emplace_back(d, static_cast<int>(a), static_cast<int>(v));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  int added = 0;
  for (const auto& [d, a, v] : pairs) {
    (void)d;
    const auto ua = static_cast<std::size_t>(a), uv = static_cast<std::size_t>(v);
    if (pieces.degree(a) != 1)
      continue; // joined already: one join per end
    if (pieces.samePiece(a, v) &&
        !closesHole(g.nodes, adj, a, v, holeScale(scales, ua), holeScale(scales, uv), loop_factor))
      continue;
    if (!segmentInsideBetween(inside, g, scales, a, v))
      continue;
    pieces.join(g, a, v);
    ++added;
  }
  normalizeEdges(g);
  return added;
}

int
dropDoubledTips(Graph& g, const NodeScales& scales, double loop_factor)
{
  const std::vector<std::vector<int>> adj = adjacency(g);
  std::vector<char> drop(g.nodes.size(), 0);
  // Distance along the end's own branch (up to its junction or other end) to its nodes:
  // they are spaced closer than a radius, and those within the knot size are never what it
  // touches (farther on, a branch may curl back onto itself round a hole).
  std::vector<double> along(g.nodes.size(), std::numeric_limits<double>::infinity());
  std::vector<int> own;
  int dropped = 0;
  // The nodes in a grid: a touch and a hug look no farther than 1.5 times the largest radius.
  double r_max = 0.0;
  for (const double r : scales.radius)
    r_max = std::max(r_max, r);
  if (!(r_max > 0.0) || !std::isfinite(r_max))
    return 0;
  UniformGrid grid;
  grid.build(g.nodes, kHugFactor * r_max);
  std::vector<int> idx;
  std::vector<double> d2;
  for (std::size_t a = 0; a < g.nodes.size(); ++a) {
    if (adj[a].size() != 1 || drop[a])
      continue;
    for (const int w : own)
      along[static_cast<std::size_t>(w)] = std::numeric_limits<double>::infinity();
    const BranchWalk walk = walkBranch(g, adj, static_cast<int>(a), adj[a][0]);
    own.assign(1, static_cast<int>(a));
    own.insert(own.end(), walk.nodes.begin(), walk.nodes.end());
    along[a] = 0.0;
    for (std::size_t k = 0; k < walk.nodes.size(); ++k)
      along[static_cast<std::size_t>(walk.nodes[k])] = walk.arc[k];
    const double knot = loop_factor * holeScale(scales, a);
    // The nearest node the tip touches: within the larger of their radii, not its own
    // branch's near the tip, and not already dropped.
    const auto others = [&](std::size_t x) { return along[x] > knot && !drop[x]; };
    double nearest = std::numeric_limits<double>::infinity();
    int touched = -1;
    grid.radiusSearch(g.nodes[a], std::max(scales.radius[a], r_max), idx, d2);
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const auto v = static_cast<std::size_t>(idx[k]);
      const double d = std::sqrt(d2[k]);
      // Ties go to the lower index, whatever order the grid lists them in.
      if (others(v) && d <= std::max(scales.radius[a], scales.radius[v]) &&
          (d < nearest || (d == nearest && static_cast<int>(v) < touched))) {
        nearest = d;
        touched = static_cast<int>(v);
      }
    }
    if (touched < 0)
      continue;
    const auto v = static_cast<std::size_t>(touched);
    // The stretch of the end's branch, from the tip, whose every node is within the reach
    // of a touch of some other node: inside another tube, on either side of its axis.
    const double reach = std::max(scales.radius[a], scales.radius[v]);
    std::size_t hugging = 0;
    for (; hugging < own.size(); ++hugging) {
      const auto uw = static_cast<std::size_t>(own[hugging]);
      if (uw != a && adj[uw].size() != 2)
        break;
      grid.radiusSearch(g.nodes[uw], kHugFactor * reach, idx, d2);
      bool near = false;
      for (std::size_t k = 0; k < idx.size() && !near; ++k)
        near = others(static_cast<std::size_t>(idx[k]));
      if (!near)
        break;
    }
    const bool to_junction =
        hugging < own.size() && adj[static_cast<std::size_t>(own[hugging])].size() >= 3;
    std::size_t gone = 0;
    if (hugging > 0 &&
        (to_junction || along[static_cast<std::size_t>(own[hugging - 1])] >= 2.0 * holeScale(scales, a))) {
      // A second trace of the tube it hugs, however long the way round: the hugging
      // stretch goes.
      gone = hugging;
    } else if (!std::isfinite(along[v]) && adj[static_cast<std::size_t>(own.back())].size() >= 3 &&
               !closesHole(g.nodes, adj, static_cast<int>(a), touched, holeScale(scales, a),
                           holeScale(scales, v), loop_factor)) {
      // A knot with another branch from the same junction: the end's branch, short, runs
      // back beside it to that junction, and goes up to it.
      gone = own.size() - 1;
    }
    if (gone == 0)
      continue;
    for (std::size_t k = 0; k < gone; ++k)
      drop[static_cast<std::size_t>(own[k])] = 1;
    ++dropped;
  }
  if (dropped == 0)
    return 0;
  std::vector<Edge> kept;
  for (const Edge& e : g.edges)
    if (!drop[static_cast<std::size_t>(e[0])] && !drop[static_cast<std::size_t>(e[1])])
      kept.push_back(e);
  g.edges = std::move(kept);
  normalizeEdges(g);
  return dropped;
}

} // namespace l1skeleton
} // namespace pcl
