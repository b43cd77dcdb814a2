/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/graph/graph_cleanup.h>
#include <pcl_l1skeleton/graph/piece_joins.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/spanning_skeleton.h>

#include <algorithm>
#include <limits>
#include <set>
#include <tuple>

namespace pcl
{
namespace l1skeleton
{
namespace
{
double
edgeLength(const Graph& g, int a, int b)
{
  return (g.nodes[static_cast<std::size_t>(a)] - g.nodes[static_cast<std::size_t>(b)]).norm();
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
mergeCloseJunctions(Graph& g, const NodeScales& scales, double factor)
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
      if (chainLength(g, chain) >= factor * std::max(scales.radius[a], scales.radius[z]))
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
connectComponents(Graph& g, const NodeScales& scales, const InsideTest& inside, double loop_factor)
{
  std::vector<int> component;
  if (connectedComponents(g, component) <= 1)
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
  PieceJoins pieces(g);
  int added = 0;
  std::vector<std::size_t> closing; // pairs of free ends of pieces already joined
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [d, a, b] = pairs[k];
    (void)d;
    if (pieces.samePiece(a, b)) {
      if (pieces.degree(a) == 1 && pieces.degree(b) == 1)
        closing.push_back(k);
      continue;
    }
    if (!segmentInsideBetween(inside, g, scales, a, b))
      continue;
    pieces.join(g, a, b);
    ++added;
  }
  // A ring that tracing left in pieces is joined into one long arc above, and its last gap
  // lies between two pieces that are connected already. Such a gap, between two ends still
  // free, is closed like the others when the arc around it is a hole of the shape (the
  // rule of spanningSkeleton): the path the other way round is longer than loop_factor
  // times the larger scale of the two ends, max(radius, h/2).
  for (const std::size_t k : closing) {
    const auto [d, a, b] = pairs[k];
    (void)d;
    if (pieces.degree(a) != 1 || pieces.degree(b) != 1)
      continue;
    const double bound = loop_factor * std::max(holeScale(scales, static_cast<std::size_t>(a)),
                                                holeScale(scales, static_cast<std::size_t>(b)));
    if (boundedPathLength(g.nodes, pieces.adjacency(), a, b, bound, false) <= bound ||
        !segmentInsideBetween(inside, g, scales, a, b))
      continue;
    pieces.join(g, a, b);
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
