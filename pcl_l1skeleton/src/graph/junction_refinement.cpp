/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/points_ahead.h>
#include <pcl_l1skeleton/common/principal_axes.h>
#include <pcl_l1skeleton/graph/branch_walk.h>
#include <pcl_l1skeleton/graph/junction_refinement.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// An elbow is made where the junction lies off a branch's line by more than this many
// local radii: outside the branch's own tube, which a straight edge from the junction would
// then leave through its side. Closer, the straight edge stays in the tube.
constexpr double kElbowRatio = 1.0;
// ... and only on a branch whose line is within 45 degrees of another's at the junction
// (cos 45 degrees): branches that leave side by side, as legs from a pelvis. Where the
// lines cross at a wider angle the junction is where they meet, and a foot off a line is a
// bend of that branch, which an elbow would turn into a kink.
const double kSideBySideCos = std::sqrt(0.5);

// Centroid and principal direction of some nodes; false when they do not define a line.
bool
fitLine(const Graph& g, const std::vector<int>& nodes, Eigen::Vector3d& centre, Eigen::Vector3d& dir)
{
  if (nodes.size() < 2)
    return false;
  const PrincipalAxes pa = principalAxes(g.nodes, nodes);
  centre = pa.centroid;
  if (!(pa.eigenvalues[2] > 0.0))
    return false;
  dir = pa.axes.col(2).normalized();
  return true;
}

/** One branch at a junction: its walk from the junction, where its rounded part ends
 *  (begin, as an arc length) and its fitted line, if its nodes define one. */
struct JunctionBranch
{
  BranchWalk walk;
  double begin = 0.0;
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> line; // centre, direction
};

/** The branch from junction j through its neighbour n, with the line fitted to its
 *  degree-2 nodes between the end of the rounded part (about h/2 along it) and 2h. */
JunctionBranch
junctionBranch(const Graph& g, const std::vector<std::vector<int>>& adj, int j, int n, double h)
{
  JunctionBranch branch;
  branch.walk = walkBranch(g, adj, j, n, 2.0 * h);
  const BranchWalk& w = branch.walk;
  // The rounded part is about h/2 long; a branch shorter than h keeps its outer half.
  const double total = w.arc.back();
  branch.begin = std::min(0.5 * h, 0.5 * total);
  const double end = std::min(2.0 * h, total);
  std::vector<int> fit;
  for (std::size_t k = 0; k < w.nodes.size(); ++k)
    if (w.arc[k] >= branch.begin && w.arc[k] <= end && adj[static_cast<std::size_t>(w.nodes[k])].size() == 2)
      fit.push_back(w.nodes[k]);
  Eigen::Vector3d c, d;
  if (fitLine(g, fit, c, d))
    branch.line = std::make_pair(c, d);
  return branch;
}

/** Where branch c should meet the junction's new place p through an elbow, if anywhere:
 *  at p's foot on the branch's line, when that line runs within 45 degrees of another
 *  branch's (side by side, as legs from a pelvis), lies more than a radius and at most h
 *  from p, the kept node keep lies beyond the foot, and both segments are inside. */
std::optional<Eigen::Vector3d>
elbowOf(const std::vector<JunctionBranch>& branches,
        std::size_t c,
        const Eigen::Vector3d& p,
        double junction_radius,
        const Eigen::Vector3d& keep,
        double keep_radius,
        double h,
        const InsideTest& inside)
{
  if (!branches[c].line)
    return std::nullopt;
  const auto& [lc, ld] = *branches[c].line;
  bool side_by_side = false;
  for (std::size_t o = 0; o < branches.size(); ++o)
    side_by_side |= o != c && branches[o].line && std::abs(branches[o].line->second.dot(ld)) >= kSideBySideCos;
  if (!side_by_side)
    return std::nullopt;
  const Eigen::Vector3d foot = lc + (p - lc).dot(ld) * ld;
  const double off = (foot - p).norm();
  // The node kept lies beyond the foot, seen from the junction.
  const Eigen::Vector3d out = (keep - p).dot(ld) >= 0.0 ? ld : Eigen::Vector3d(-ld);
  if (off > kElbowRatio * keep_radius && off <= h && (keep - foot).dot(out) > 0.0 &&
      inside.segmentInside(p, junction_radius, foot, keep_radius) &&
      inside.segmentInside(foot, keep_radius, keep, keep_radius))
    return foot;
  return std::nullopt;
}
} // namespace

int
refineJunctions(Graph& g, const NodeScales& scales, const InsideTest& inside)
{
  int moved = 0;
  const auto adj = adjacency(g);
  std::vector<Edge> removed, added;
  std::set<int> touched; // nodes rewired by a junction, which no other may change
  for (std::size_t j = 0; j < g.nodes.size(); ++j) {
    if (adj[j].size() < 3)
      continue;
    const double h = scales.h[j];
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    std::vector<JunctionBranch> branches;
    int lines = 0;
    for (const int n : adj[j]) {
      branches.push_back(junctionBranch(g, adj, static_cast<int>(j), n, h));
      if (const auto& line = branches.back().line) {
        const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - line->second * line->second.transpose();
        a += proj;
        b += proj * line->first;
        ++lines;
      }
    }
    if (lines < 2)
      continue;
    // Held near the old place where the lines leave a direction free (parallel lines).
    const double hold = 0.05 * lines;
    a += hold * Eigen::Matrix3d::Identity();
    b += hold * g.nodes[j];
    const Eigen::Vector3d p = a.ldlt().solve(b);
    if (!p.allFinite() || (p - g.nodes[j]).norm() > h)
      continue;
    // Replace the rounded part of each branch (nodes closer than h/2 along it) by one edge.
    std::vector<std::pair<int, int>> cuts; // (first node kept, its place in the walk or -1 at 0)
    std::vector<std::optional<Eigen::Vector3d>> elbows; // none: a straight edge from the junction
    bool ok = true;
    for (std::size_t c = 0; c < branches.size(); ++c) {
      const BranchWalk& w = branches[c].walk;
      std::size_t k = 0;
      while (k < w.nodes.size() && w.arc[k] < branches[c].begin && adj[static_cast<std::size_t>(w.nodes[k])].size() == 2)
        ++k;
      if (k == w.nodes.size()) {
        ok = false;
        break;
      }
      if (std::any_of(w.nodes.begin(), w.nodes.begin() + static_cast<std::ptrdiff_t>(k) + 1,
                      [&](int v) { return touched.count(v) > 0; })) {
        ok = false;
        break;
      }
      const int keep = w.nodes[k];
      const auto uk = static_cast<std::size_t>(keep);
      // The junction moves only where the straight edge would be inside too: an elbow
      // improves the way a branch reaches an accepted junction, it does not make one
      // acceptable (a least-squares point on the rim of a thick part, whose straight
      // edges leave the shape, stays rejected). Tested first, so that a rejected junction
      // costs no elbow's inside tests.
      if (!inside.segmentInside(p, scales.radius[j], g.nodes[uk], scales.radius[uk])) {
        ok = false;
        break;
      }
      // Side by side with another branch, a branch leaves the junction square to its line
      // (at the hip, not straight from the pelvis's middle), when there is a node of its
      // rounded part to put at that corner.
      elbows.push_back(k > 0 ? elbowOf(branches, c, p, scales.radius[j], g.nodes[uk], scales.radius[uk], h, inside)
                             : std::nullopt);
      cuts.emplace_back(keep, k > 0 ? static_cast<int>(k) : -1);
    }
    if (!ok)
      continue;
    for (std::size_t c = 0; c < branches.size(); ++c) {
      const auto& w = branches[c].walk;
      const int dropped = cuts[c].second;
      if (dropped < 0)
        continue; // the first node already lies beyond the rounded part
      int prev = static_cast<int>(j);
      for (int i = 0; i <= dropped; ++i) {
        const int v = w.nodes[static_cast<std::size_t>(i)];
        removed.push_back({std::min(prev, v), std::max(prev, v)});
        prev = v;
      }
      if (elbows[c]) {
        // The last node of the rounded part becomes the elbow: the branch leaves the
        // junction square to its own line, as a leg leaves the pelvis at the hip.
        const int v = w.nodes[static_cast<std::size_t>(dropped - 1)];
        g.nodes[static_cast<std::size_t>(v)] = *elbows[c];
        added.push_back({std::min(static_cast<int>(j), v), std::max(static_cast<int>(j), v)});
        added.push_back({std::min(v, cuts[c].first), std::max(v, cuts[c].first)});
        continue;
      }
      added.push_back({static_cast<int>(j), cuts[c].first});
    }
    // The nodes this junction rewired (dropped ones and the ones it now links to) are left
    // alone by the other junctions, so two cuts never undo each other on a short branch.
    touched.insert(static_cast<int>(j));
    for (std::size_t c = 0; c < branches.size(); ++c) {
      const auto& w = branches[c].walk;
      const int last = std::max(cuts[c].second, 0);
      for (int i = 0; i <= last && i < static_cast<int>(w.nodes.size()); ++i)
        touched.insert(w.nodes[static_cast<std::size_t>(i)]);
    }
    g.nodes[j] = p;
    ++moved;
  }
  const std::set<Edge> gone(removed.begin(), removed.end());
  g.edges.erase(std::remove_if(g.edges.begin(), g.edges.end(), [&](const Edge& e) { return gone.count(e) > 0; }),
                g.edges.end());
  g.edges.insert(g.edges.end(), added.begin(), added.end());
  normalizeEdges(g);
  return moved;
}

int
extendTips(Graph& g, const NodeScales& scales, const Points& points, const NeighborSearch& search)
{
  int moved = 0;
  const auto adj = adjacency(g);
  std::vector<double> ahead;
  for (std::size_t e = 0; e < g.nodes.size(); ++e) {
    if (adj[e].size() != 1)
      continue;
    const double h = scales.h[e];
    const BranchWalk w = walkBranch(g, adj, static_cast<int>(e), adj[e][0], h);
    std::vector<int> fit{static_cast<int>(e)};
    for (std::size_t k = 0; k < w.nodes.size(); ++k)
      if (adj[static_cast<std::size_t>(w.nodes[k])].size() == 2)
        fit.push_back(w.nodes[k]);
    // The walk stops at h already: every node of it counts.
    const double r = tubeRadiusBehindEnd(w, adj, scales.radius);
    Eigen::Vector3d c, d;
    if (!(r > 0.0) || !fitLine(g, fit, c, d))
      continue;
    if (d.dot(g.nodes[e] - c) < 0.0)
      d = -d;
    // The surface ahead of the end is continuous: follow it while consecutive points along
    // the line are closer than a quarter radius, so that isolated outliers beyond the tip
    // do not pull it out.
    pointsAhead(points, search, g.nodes[e], d, h + r, 1.5 * r, ahead);
    double reach = 0.0;
    for (const double t : ahead) {
      if (t - reach > 0.25 * r)
        break;
      reach = t;
    }
    const double step = reach - r;
    if (step > 0.0) {
      g.nodes[e] += step * d;
      ++moved;
    }
  }
  return moved;
}

} // namespace l1skeleton
} // namespace pcl
