/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/parallel.h>
#include <pcl_l1skeleton/common/points_ahead.h>
#include <pcl_l1skeleton/graph/branch_resampling.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/recentering/recenter_skeleton.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// A node's second fit (at the scale of its section's circle) is the same circle when their
// radii differ by at most this fraction.
constexpr double kSameCircle = 0.25;
} // namespace

int
recenterSkeleton(Graph& g,
                 std::vector<double>& radius,
                 const Points& points,
                 const NeighborSearch& search,
                 double min_scale,
                 const RecenteringOptions& options,
                 int threads)
{
  const auto adj = adjacency(g);
  const auto n = static_cast<std::ptrdiff_t>(g.nodes.size());
  std::vector<RecenteredNode> fitted(g.nodes.size());
  std::vector<char> tried(g.nodes.size(), 0);
  // A section whose window holds a junction cuts more than one tube: there the loose fit of
  // a noisy tube (max_noisy_rms_ratio) can be a circle round two arms whose noise hides the
  // lack of fit (on the noisy Y scan of ../shared/data it bent both arms towards the fork).
  std::vector<Eigen::Vector3d> junctions;
  for (std::size_t v = 0; v < g.nodes.size(); ++v)
    if (adj[v].size() >= 3)
      junctions.push_back(g.nodes[v]);
  RecenteringOptions near_junction = options;
  near_junction.max_noisy_rms_ratio = 0.0;
  const int nthreads = resolveThreads(threads);
  (void)nthreads;
#pragma omp parallel for num_threads(nthreads) schedule(dynamic, 8) if (n > 64)
  for (std::ptrdiff_t v = 0; v < n; ++v) {
    const auto& nb = adj[static_cast<std::size_t>(v)];
    if (nb.size() != 2)
      continue;
    const Eigen::Vector3d tangent = g.nodes[static_cast<std::size_t>(nb[1])] - g.nodes[static_cast<std::size_t>(nb[0])];
    if (tangent.norm() <= 0.0)
      continue;
    const Eigen::Vector3d& x = g.nodes[static_cast<std::size_t>(v)];
    const auto fitAt = [&](double scale) {
      const double window = options.search_ratio * scale;
      const bool sees_junction = std::any_of(junctions.begin(), junctions.end(), [&](const Eigen::Vector3d& j) {
        return (j - x).squaredNorm() <= window * window;
      });
      return recenterNode(x, tangent.normalized(), scale, points, search, sees_junction ? near_junction : options);
    };
    const double scale = sectionScale(min_scale, radius[static_cast<std::size_t>(v)]);
    RecenteredNode fit = fitAt(scale);
    // On a tube scanned from one side the contraction leaves x near the seen surface, and
    // the points about it give a radius far below the tube's: the section's circle is then
    // right but lies farther from x than that scale lets a centre move (a one-view 20K torus:
    // every node refused, 0.83 radii off). The circle, found within the window, measures
    // the tube: fit once more at its scale, under the same tests, and take the fit only if
    // it is that circle again. The wider window can reach another tube, and a circle round
    // parts of two (on the noisy one-view cube, 2-5 times an edge's radius) can pass the
    // tests there: such fits moved 6 of the cube's nodes onto other edges.
    if (!fit.moved && fit.section_radius > 0.0 && fit.section_radius <= options.search_ratio * scale) {
      const double wider = sectionScale(min_scale, fit.section_radius);
      if (wider > scale) {
        RecenteredNode again = fitAt(wider);
        if (again.moved && std::abs(again.radius - fit.section_radius) <= kSameCircle * fit.section_radius)
          fit = again;
      }
    }
    fitted[static_cast<std::size_t>(v)] = fit;
    tried[static_cast<std::size_t>(v)] = 1;
  }
  int moved = 0;
  for (std::size_t v = 0; v < g.nodes.size(); ++v)
    if (tried[v] && fitted[v].moved) {
      g.nodes[v] = fitted[v].position;
      if (fitted[v].radius > 0.0)
        radius[v] = fitted[v].radius;
      ++moved;
    }

  // Before the smoothing, which would otherwise pull the last re-centred node towards a
  // hooked tip.
  alignTipsWithBranches(g, radius, points, search);
  // "... and then the curved branch is smoothed" (Section 4.4): one pass per branch.
  const BranchChains branches = decomposeBranches(g);
  for (std::size_t b = 0; b < branches.chains.size(); ++b) {
    const auto& chain = branches.chains[b];
    Points poly;
    for (const int v : chain)
      poly.push_back(g.nodes[static_cast<std::size_t>(v)]);
    smoothPolyline(poly, branches.closed[b] != 0, 1);
    for (std::size_t k = 0; k < chain.size(); ++k)
      g.nodes[static_cast<std::size_t>(chain[k])] = poly[k];
  }
  return moved;
}

int
alignTipsWithBranches(Graph& g,
                      const std::vector<double>& radius,
                      const Points& points,
                      const NeighborSearch& search)
{
  const auto adj = adjacency(g);
  int moved = 0;
  std::vector<double> ahead;
  for (std::size_t e = 0; e < g.nodes.size(); ++e) {
    if (adj[e].size() != 1)
      continue;
    const auto a = static_cast<std::size_t>(adj[e][0]);
    if (adj[a].size() != 2)
      continue;
    const auto b = static_cast<std::size_t>(adj[a][0] == static_cast<int>(e) ? adj[a][1] : adj[a][0]);
    const Eigen::Vector3d axis = g.nodes[a] - g.nodes[b];
    const double length = axis.norm();
    if (!(length > 0.0))
      continue;
    const Eigen::Vector3d d = axis / length;
    double s = (g.nodes[e] - g.nodes[a]).dot(d);
    if (!(s > 0.0))
      continue;
    // How far the input points within the tube ahead of a reach along the axis: the mean
    // over the last quarter radius of them, not the farthest one. An axis tilted by phi
    // (the fits' noise) moves the farthest point of an open rim on by r phi, and the
    // mean of the rim not at all.
    const double tube = 1.5 * radius[a];
    pointsAhead(points, search, g.nodes[a], d, std::hypot(s, tube), tube, ahead);
    // No point ahead (a radius of 0, or no data there): no axis to follow and nothing to
    // bound the tip by; it stays rather than fall onto a.
    if (ahead.empty())
      continue;
    // ahead is sorted: the last quarter radius is its tail.
    const auto tail = std::lower_bound(ahead.begin(), ahead.end(), ahead.back() - 0.25 * radius[a]);
    const double sum = std::accumulate(tail, ahead.end(), 0.0);
    s = std::min(s, sum / static_cast<double>(ahead.end() - tail));
    const Eigen::Vector3d tip = g.nodes[a] + s * d;
    if (tip != g.nodes[e]) {
      g.nodes[e] = tip;
      ++moved;
    }
  }
  return moved;
}

} // namespace l1skeleton
} // namespace pcl
