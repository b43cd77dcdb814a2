/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/branch_resampling.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace l1skeleton
{
Points
resamplePolyline(const Points& polyline, double spacing, bool closed)
{
  Points pts = polyline;
  if (closed && !pts.empty())
    pts.push_back(pts.front());
  if (pts.size() < 2 || !(spacing > 0.0))
    return polyline;
  std::vector<double> arc(pts.size(), 0.0);
  for (std::size_t k = 1; k < pts.size(); ++k)
    arc[k] = arc[k - 1] + (pts[k] - pts[k - 1]).norm();
  const double length = arc.back();
  const int min_segments = closed ? 3 : 1;
  const int segments = std::max(min_segments, static_cast<int>(std::ceil(length / spacing - 1e-9)));
  Points out;
  out.reserve(static_cast<std::size_t>(segments) + 1);
  std::size_t k = 1;
  for (int s = 0; s <= segments; ++s) {
    if (closed && s == segments)
      break; // the loop closes on the first point
    const double t = length * s / segments;
    while (k + 1 < pts.size() && arc[k] < t)
      ++k;
    const double span = arc[k] - arc[k - 1];
    const double u = span > 0.0 ? std::clamp((t - arc[k - 1]) / span, 0.0, 1.0) : 0.0;
    out.push_back(pts[k - 1] + u * (pts[k] - pts[k - 1]));
  }
  if (!closed)
    out.back() = pts.back(); // exactly the end, not a rounded copy of it
  return out;
}

void
smoothPolyline(Points& p, bool closed, int passes)
{
  const std::size_t n = p.size();
  if (n < 3)
    return;
  for (int pass = 0; pass < passes; ++pass) {
    Points next = p;
    for (std::size_t i = 0; i < n; ++i) {
      if (!closed && (i == 0 || i + 1 == n))
        continue;
      const auto& a = p[(i + n - 1) % n];
      const auto& b = p[(i + 1) % n];
      next[i] = 0.25 * a + 0.5 * p[i] + 0.25 * b;
    }
    p = std::move(next);
  }
}

Graph
resampleBranches(const Graph& graph, double spacing, int passes, std::vector<int>* source)
{
  Graph out;
  std::vector<int> src;
  const auto degree = nodeDegrees(graph);
  // Junctions and ends (every node of degree other than 2) are kept as they are.
  std::vector<int> kept(graph.nodes.size(), -1);
  for (std::size_t i = 0; i < graph.nodes.size(); ++i)
    if (degree[i] != 2 && degree[i] > 0) {
      kept[i] = static_cast<int>(out.nodes.size());
      out.nodes.push_back(graph.nodes[i]);
      src.push_back(static_cast<int>(i));
    }
  const BranchChains branches = decomposeBranches(graph);
  for (std::size_t b = 0; b < branches.chains.size(); ++b) {
    const auto& chain = branches.chains[b];
    const bool closed = branches.closed[b] != 0;
    Points poly;
    for (const int v : chain)
      poly.push_back(graph.nodes[static_cast<std::size_t>(v)]);
    Points fresh = resamplePolyline(poly, spacing, closed);
    smoothPolyline(fresh, closed, passes);
    std::vector<int> ids;
    for (std::size_t k = 0; k < fresh.size(); ++k) {
      if (!closed && (k == 0 || k + 1 == fresh.size())) {
        ids.push_back(kept[static_cast<std::size_t>(k == 0 ? chain.front() : chain.back())]);
        continue;
      }
      ids.push_back(static_cast<int>(out.nodes.size()));
      out.nodes.push_back(fresh[k]);
      src.push_back(-1);
    }
    for (std::size_t k = 1; k < ids.size(); ++k)
      out.edges.push_back({ids[k - 1], ids[k]});
    if (closed && ids.size() >= 3)
      out.edges.push_back({ids.back(), ids.front()});
  }
  normalizeEdges(out);
  if (source)
    *source = std::move(src);
  return out;
}

} // namespace l1skeleton
} // namespace pcl
