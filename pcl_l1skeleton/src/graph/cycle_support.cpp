/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/cycle_support.h>
#include <pcl_l1skeleton/common/order_statistics.h>
#include <pcl_l1skeleton/common/principal_axes.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <tuple>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// A probe's window, in local radii: a tube piece twice as long as it is wide on either
// side (with two radii, noise on one-sided scans swamps the axis).
constexpr double kAxisWindow = 4.0;
// An axis is clear where the largest eigenvalue of the scatter is this many times the next.
constexpr double kClearAxisRatio = 2.0;
// Fewest points in a window to judge its axis.
constexpr std::size_t kMinWindowPoints = 10;
// Windows holding fewer than this fraction of the chain's median count are not judged.
constexpr double kMinCountRatio = 0.5;
// Probes along a chain are this many local radii apart, and at most kMaxProbes (a chain
// hundreds of radii long is then probed evenly, more sparsely).
constexpr double kProbeSpacing = 0.5;
constexpr std::size_t kMaxProbes = 256;
// A chain whose judged probes' median cosine is below this (53 degrees) crosses the data.
// Over the 20K report's 384 cases (seeds 0-7): 0.735 or more on the 832 judged chains on
// the cycles of the torus, the ladder and the cube (95% of them above 0.978); 0.05-0.56 on
// the 8 chains cut, all on false loops of the genus-0 shapes.
constexpr double kMinMedianCosine = 0.6;
// Fewest judged probes to cut a chain: the false chains across a helix's coils are short,
// and the windows near their ends see the coils' junctions.
constexpr int kMinJudged = 2;
// Fewest judged probes, as a share of those placed, to cut a chain. Where most windows show
// no clear axis, the local radius misjudges the tube (a tube scanned from one side, whose
// windows are patches of its seen surface) and the few clear ones say little: over the 20K
// report's cases (seeds 0-6), the chains rightly cut (on the false loops of a helix and a
// tree) had 30% to 86% of their probes judged; those with 4% or 5% were a ladder's rung
// (a real hole lost) and a figure's limb, and a torus scanned from one side lost its whole
// ring (7 of 217 probes judged) wherever a spur made the ring a chain.
constexpr double kMinJudgedShare = 0.25;

const Eigen::Vector3d&
node(const Graph& g, const std::vector<int>& chain, std::size_t k)
{
  return g.nodes[static_cast<std::size_t>(chain[k])];
}

std::pair<int, int>
sortedPair(int a, int b)
{
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

// Whether a chain lies on a cycle. Its interior nodes have degree 2, so it does when its
// first edge is not a bridge: its first node still reaches its second without that edge
// (round the rest of the cycle, or round the chain itself when it returns to its junction).
bool
onCycle(const std::vector<std::vector<int>>& adj, const std::vector<int>& chain)
{
  const int a = chain[0], b = chain[1];
  std::vector<char> seen(adj.size(), 0);
  std::vector<int> stack{a};
  seen[static_cast<std::size_t>(a)] = 1;
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    for (const int v : adj[static_cast<std::size_t>(u)]) {
      if (u == a && v == b)
        continue; // the first edge itself
      if (v == b)
        return true;
      if (!seen[static_cast<std::size_t>(v)]) {
        seen[static_cast<std::size_t>(v)] = 1;
        stack.push_back(v);
      }
    }
  }
  return false;
}

std::vector<std::pair<int, int>>
chainEdges(const std::vector<int>& chain)
{
  std::vector<std::pair<int, int>> edges;
  for (std::size_t k = 0; k + 1 < chain.size(); ++k)
    edges.push_back(sortedPair(chain[k], chain[k + 1]));
  std::sort(edges.begin(), edges.end());
  return edges;
}
} // namespace

ChainAxisSupport
chainAxisSupport(const Graph& g,
                 const std::vector<int>& chain,
                 const std::vector<double>& radius,
                 const Points& points,
                 const NeighborSearch& search)
{
  ChainAxisSupport support;
  if (chain.size() < 2)
    return support;
  // The chain as a polyline by arc length, with the local radius interpolated along it.
  std::vector<double> arc{0.0};
  for (std::size_t k = 1; k < chain.size(); ++k)
    arc.push_back(arc.back() + (node(g, chain, k) - node(g, chain, k - 1)).norm());
  const double length = arc.back();
  const auto at = [&](double t, Eigen::Vector3d& x, double& r) {
    t = std::min(std::max(t, 0.0), length);
    std::size_t k = static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), t) - arc.begin());
    k = std::min(std::max<std::size_t>(k, 1), chain.size() - 1);
    const double span = arc[k] - arc[k - 1];
    const double f = span > 0.0 ? (t - arc[k - 1]) / span : 0.0;
    x = node(g, chain, k - 1) + f * (node(g, chain, k) - node(g, chain, k - 1));
    const double ra = radius[static_cast<std::size_t>(chain[k - 1])];
    r = ra + f * (radius[static_cast<std::size_t>(chain[k])] - ra);
  };
  // Per probe: the points in its window, whether their axis is clear, its cosine.
  struct Probe
  {
    std::size_t count;
    bool clear;
    double cosine;
  };
  std::vector<Probe> probes;
  std::vector<int> idx;
  std::vector<double> d2;
  // Probes half a local radius apart, none within a local radius of either end (a
  // junction's surroundings hold several tubes).
  const double r_front = radius[static_cast<std::size_t>(chain.front())];
  const double r_back = radius[static_cast<std::size_t>(chain.back())];
  if (!(r_front > 0.0) || !(r_back > 0.0) || !std::isfinite(r_front + r_back))
    return support;
  double t = r_front;
  while (t <= length - r_back && probes.size() < kMaxProbes) {
    Eigen::Vector3d x, before, after;
    double r, unused;
    at(t, x, r);
    if (!(r > 0.0) || !std::isfinite(r))
      break;
    at(t - r, before, unused);
    at(t + r, after, unused);
    t += std::max(kProbeSpacing * r, length / static_cast<double>(kMaxProbes));
    const Eigen::Vector3d tangent = after - before;
    if (!(tangent.norm() > 0.0))
      continue;
    search.radiusSearch(x, kAxisWindow * r, idx, d2);
    Probe probe{idx.size(), false, 1.0};
    if (idx.size() >= kMinWindowPoints) {
      const PrincipalAxes pa = principalAxes(points, idx);
      const Eigen::Vector3d& lambda = pa.eigenvalues; // ascending
      probe.clear = lambda(2) >= kClearAxisRatio * lambda(1);
      probe.cosine = std::abs(pa.axes.col(2).dot(tangent.normalized()));
    }
    probes.push_back(probe);
  }
  // A stretch the scanner barely saw holds few points, whatever they show (outliers, the
  // rim of the seen side): only windows holding at least half the chain's median count are
  // judged. A chain between two tubes side by side has both tubes' surfaces around it.
  std::vector<std::size_t> counts;
  for (const Probe& probe : probes)
    counts.push_back(probe.count);
  const double min_count = kMinCountRatio * static_cast<double>(upperMedian(std::move(counts)));
  std::vector<double> cosines;
  for (const Probe& probe : probes)
    if (probe.clear && static_cast<double>(probe.count) >= min_count)
      cosines.push_back(probe.cosine);
  support.probes = static_cast<int>(probes.size());
  support.judged = static_cast<int>(cosines.size());
  support.median_cosine = upperMedian(std::move(cosines), 1.0);
  return support;
}

int
cutUnsupportedCycleChains(Graph& g,
                          const std::vector<double>& radius,
                          const Points& points,
                          const NeighborSearch& search)
{
  const BranchChains branches = decomposeBranches(g);
  std::vector<std::vector<int>> adj = adjacency(g);
  // The candidates: open chains on a cycle, worst supported first (ties by chain order).
  std::vector<std::tuple<double, std::size_t>> unsupported;
  for (std::size_t c = 0; c < branches.chains.size(); ++c) {
    const std::vector<int>& chain = branches.chains[c];
    if (branches.closed[c] || !onCycle(adj, chain))
      continue;
    const ChainAxisSupport s = chainAxisSupport(g, chain, radius, points, search);
    if (s.judged >= kMinJudged && s.judged >= kMinJudgedShare * s.probes &&
        s.median_cosine < kMinMedianCosine)
      unsupported.emplace_back(s.median_cosine, c);
  }
  std::sort(unsupported.begin(), unsupported.end());
  int cut = 0;
  for (const auto& candidate : unsupported) {
    const std::vector<int>& chain = branches.chains[std::get<1>(candidate)];
    // An earlier cut may have left this chain the only way between its ends.
    if (!onCycle(adj, chain))
      continue;
    const std::vector<std::pair<int, int>> edges = chainEdges(chain);
    g.edges.erase(std::remove_if(g.edges.begin(), g.edges.end(),
                                 [&](const Edge& e) {
                                   return std::binary_search(edges.begin(), edges.end(),
                                                             sortedPair(e[0], e[1]));
                                 }),
                  g.edges.end());
    adj = adjacency(g);
    ++cut;
  }
  return cut;
}

} // namespace l1skeleton
} // namespace pcl
