/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/residual_branches.h>
#include <pcl_l1skeleton/common/linked_components.h>
#include <pcl_l1skeleton/common/order_statistics.h>
#include <pcl_l1skeleton/common/parallel.h>
#include <pcl_l1skeleton/common/segment_distance.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/straight_chain.h>
#include <pcl_l1skeleton/recentering/recenter_skeleton.h>
#include <pcl_l1skeleton/recentering/recentering.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// A point farther than this many local radii from every edge is not the surface of any of
// the skeleton's tubes. Two: the noise of the report's noisy scans (0.005 of the diagonal)
// is a third of the synthetic tree's thinnest radius, so its surface points pass 2 radii
// about once in a thousand, too sparsely to link into a cluster.
constexpr double kResidualRadii = 2.0;
// Residual points this close (in h0) belong to one limb. A quarter: a surface's points are
// far closer than that at every size (h0 shrinks as n^(-1/3), the spacing as n^(-1/2)),
// and two twigs that leave one parent side by side stay apart.
constexpr double kLinkRatio = 0.25;
// Fewest points of a cluster worth a branch (fewer are outliers or scraps of a surface).
constexpr std::size_t kMinClusterPoints = 30;
// A new branch is at least this many radii of the node it grows from long: a shorter one
// is a bump of that node's tube (pruneShortSpurs drops spurs under 1.5 junction radii).
constexpr double kMinLengthRadii = 2.0;
// Each round reaches one level further into a branched limb; the synthetic tree has three
// below its trunk.
constexpr int kMaxRounds = 6;
// A node nearest to fewer points than this keeps its own radius as its surface's.
constexpr std::size_t kMinSurfacePoints = 8;
// The surface radius of a node is this quantile of its points' distances. Below the median:
// the node at a twig's base is nearest to the twig's points too, which a median lets
// explain. Over method seeds 0-7 of the 20K report (384 cases), with the rules below and a
// rule, since dropped, that a branch stand out of its node's surface by 1.5 of its radii
// (without it: 269 passed, tree coverage 0.570, other shapes 0.9681 and 0.9679):
//
//   quantile                 0.15    0.2     0.25    0.35    0.5     (without the step)
//   passed                   270     270     271     270     270     270
//   tree coverage            0.540   0.564   0.579   0.565   0.505   0.449
//   tree precision           0.739   0.741   0.740   0.731   0.729   0.756
//   coverage, other shapes   0.9669  0.9669  0.9678  0.9679  0.9653  0.9642
//   precision, other shapes  0.9684  0.9683  0.9677  0.9680  0.9694  0.9699
//   ends of the "all" cube   -       -       16      12      -       8 (over the 8 seeds)
//
// 0.25 finds a little more of the tree, but lays false limbs on the fully degraded cube
// (whose truth has no end): one at seed 0, where Loops.ACubeScannedWithEveryDefect... fails.
constexpr double kSurfaceQuantile = 0.35;
// And at most this many h0 long.
constexpr double kMaxLengthRatio = 2.0;
// Sectors round a new branch's axis, of which at least kMinSectorsHeld hold kMinSectorPoints
// of its points or more. On the 20K report's scans the tree's twigs fill 10 to 12 of 12, while
// the residual patches of the fully degraded ladder and cube (noise, outliers, one view)
// fill 4 to 7.
constexpr int kSectors = 12;
constexpr int kMinSectorsHeld = 8;
constexpr int kMinSectorPoints = 2;
// A cluster of which more than this fraction already had a branch laid for it is that
// limb again, still residual round a chain that did not explain it: it gets no second one.
constexpr double kMaxReusedFraction = 0.5;
constexpr double kPi = 3.14159265358979323846;
// A new branch makes at least 30 degrees with every edge at the node it grows from (the
// synthetic tree's branches leave at 40 degrees or more).
constexpr double kMaxParallelCosine = 0.866;

// A limb's new branch: from the node it grows from to its end, with the limb's radius.
struct Limb
{
  int from = -1;
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// The branch of one cluster of residual points, or from = -1 when it has none.
Limb
limbOf(const std::vector<int>& members,
       const std::vector<SkeletonDistance>& distance, // per member
       const Graph& g,
       const std::vector<std::vector<int>>& adj,
       const std::vector<double>& surface, // per node its surface radius
       const Points& q,
       const InsideTest& inside,
       double h0)
{
  Limb limb;
  // It grows from the node nearest to it, towards the point of it farthest from that node.
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < members.size(); ++k)
    if (distance[k].sqr_distance < distance[nearest].sqr_distance)
      nearest = k;
  int from = distance[nearest].node;
  if (from < 0)
    return limb;
  const Eigen::Vector3d near_node = g.nodes[static_cast<std::size_t>(from)];
  std::size_t farthest = 0;
  double far2 = -1.0;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const double d2 = (q[static_cast<std::size_t>(members[k])] - near_node).squaredNorm();
    if (d2 > far2) {
      far2 = d2;
      farthest = k;
    }
  }
  const Eigen::Vector3d tip = q[static_cast<std::size_t>(members[farthest])];
  // The limb leaves its parent where its axis, from its far end back through its centroid,
  // meets the skeleton: the node nearest to it can lie up the parent by the limb's slant.
  {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const int j : members)
      c += q[static_cast<std::size_t>(j)];
    c /= static_cast<double>(members.size());
    if ((tip - c).norm() > 0.0) {
      const Eigen::Vector3d back = (c - tip).normalized();
      double best_perp = std::numeric_limits<double>::infinity();
      for (std::size_t v = 0; v < g.nodes.size(); ++v) {
        const Eigen::Vector3d d = g.nodes[v] - c;
        const double s = d.dot(back);
        if (s <= 0.0 || d.norm() > kMaxLengthRatio * h0)
          continue;
        const double perp = (d - s * back).norm();
        if (perp <= surface[v] && perp < best_perp) {
          from = static_cast<int>(v);
          best_perp = perp;
        }
      }
    }
  }
  const Eigen::Vector3d origin = g.nodes[static_cast<std::size_t>(from)];
  const double reach = (tip - origin).norm();
  if (!(reach > 0.0))
    return limb;
  const Eigen::Vector3d u = (tip - origin) / reach;
  // It leaves its parent at an angle: residual points along an edge's own line are that
  // tube's surface, which the skeleton explains badly there (it cuts a corner, or stops
  // short), not a limb of it.
  for (const int w : adj[static_cast<std::size_t>(from)]) {
    const Eigen::Vector3d e = g.nodes[static_cast<std::size_t>(w)] - origin;
    if (e.norm() > 0.0 && std::abs(u.dot(e.normalized())) > kMaxParallelCosine)
      return limb;
  }
  // The limb's radius: its points' median distance from the line to the tip.
  std::vector<double> rho;
  rho.reserve(members.size());
  for (const int j : members) {
    const Eigen::Vector3d d = q[static_cast<std::size_t>(j)] - origin;
    rho.push_back((d - d.dot(u) * u).norm());
  }
  const double r = upperMedian(std::move(rho), 0.0);
  const double r_from = surface[static_cast<std::size_t>(from)];
  const double length = reach - r; // the farthest point is on the cap, a radius past the end
  // A limb is short: the contraction found every longer one (a lost long tube is
  // recoverUncoveredTubes' case).
  if (!(r > 0.0) || !(length >= kMinLengthRadii * r_from) || length > kMaxLengthRatio * h0)
    return limb;
  const Eigen::Vector3d end = origin + length * u;
  if (!inside.segmentInside(origin, r_from, end, r))
    return limb;
  // Its points lie round its axis: a tube's surface, not a patch of one side of the
  // parent's (the unexplained noise of a one-sided scan), a flat fin or a streak of outliers.
  {
    const Eigen::Vector3d e1 = u.unitOrthogonal(), e2 = u.cross(e1);
    std::vector<int> in_sector(kSectors, 0);
    for (const int j : members) {
      const Eigen::Vector3d d = q[static_cast<std::size_t>(j)] - origin;
      const double angle = std::atan2(d.dot(e2), d.dot(e1)); // in [-pi, pi]
      const int k = static_cast<int>((angle + kPi) / (2.0 * kPi) * kSectors);
      ++in_sector[static_cast<std::size_t>(std::clamp(k, 0, kSectors - 1))];
    }
    const auto held = std::count_if(in_sector.begin(), in_sector.end(),
                                    [](int c) { return c >= kMinSectorPoints; });
    if (held < kMinSectorsHeld)
      return limb;
  }
  limb.from = from;
  limb.end = end;
  limb.radius = r;
  return limb;
}
} // namespace

std::vector<SkeletonDistance>
distancesToSkeleton(const Graph& g,
                    const Points& q,
                    const std::vector<int>* which,
                    std::vector<NearestNode> nearest,
                    int threads)
{
  const std::vector<std::vector<int>> adj = adjacency(g);
  const auto n = static_cast<std::ptrdiff_t>(nearest.size());
  const int nthreads = resolveThreads(threads);
  (void)nthreads;
#pragma omp parallel for num_threads(nthreads) schedule(static) if (n > 2000)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    NearestNode& m = nearest[static_cast<std::size_t>(k)];
    if (m.node < 0)
      continue;
    const Eigen::Vector3d& p =
        q[which ? static_cast<std::size_t>((*which)[static_cast<std::size_t>(k)]) : static_cast<std::size_t>(k)];
    // The edges at the nearest node: on a skeleton whose nodes are a fraction of a radius
    // apart along its branches, the nearest edge is one of them but where two branches
    // pass closer than their node spacing.
    const int v = m.node;
    for (const int w : adj[static_cast<std::size_t>(v)]) {
      double t = 0.0;
      const double s2 = pointSegmentSqrDistance(p, g.nodes[static_cast<std::size_t>(v)],
                                                g.nodes[static_cast<std::size_t>(w)], t);
      if (s2 < m.sqr_distance) {
        m.sqr_distance = s2;
        m.node = t <= 0.5 ? v : w;
      }
    }
  }
  return nearest;
}

int
recoverResidualBranches(Graph& g,
                        std::vector<double>& radius,
                        const Points& q,
                        const NeighborSearch& search,
                        const InsideTest& inside,
                        double h0,
                        double node_spacing,
                        double min_scale,
                        int threads,
                        std::vector<NearestNode> nearest)
{
  if (!(h0 > 0.0) || !(node_spacing > 0.0) || g.edges.empty())
    return 0;
  // The first round measures every point (listed only when some are not finite); the later
  // ones only those still residual.
  const bool all_finite =
      std::all_of(q.begin(), q.end(), [](const Eigen::Vector3d& p) { return p.allFinite(); });
  std::vector<int> candidates;
  if (!all_finite)
    for (std::size_t j = 0; j < q.size(); ++j)
      if (q[j].allFinite())
        candidates.push_back(static_cast<int>(j));
  int added = 0;
  // Per node the radius of the surface it explains: a low quantile of the distances of the
  // points nearest to it. The nodes' radius (InsideTest or the ellipse fits) is not that
  // where the fits are refused: a junction of the tree's trunk and its limbs keeps a local
  // radius of a third of the trunk's, and twice it leaves half the trunk's surface
  // unexplained.
  std::vector<double> surface(g.nodes.size(), 0.0);
  std::size_t measured = 0; // nodes below this have their surface radius
  std::vector<char> used(q.size(), 0); // points of the clusters that got a branch
  for (int round = 0; round < kMaxRounds; ++round) {
    const std::vector<int>* which = round == 0 && all_finite ? nullptr : &candidates;
    // The caller's nearest nodes serve the first round when it measures every point.
    if (which || nearest.size() != q.size())
      nearest = which ? nearestNodes(q, *which, g.nodes, 2.0 * h0, threads)
                      : nearestNodes(q, g.nodes, 2.0 * h0, threads);
    const std::vector<SkeletonDistance> distance =
        distancesToSkeleton(g, q, which, std::move(nearest), threads);
    nearest.clear(); // moved from: valid but unspecified
    const auto pointAt = [&](std::size_t k) {
      return which ? (*which)[k] : static_cast<int>(k);
    };
    {
      // Squared distances: their order, and so the quantile's, is the distances' own.
      std::vector<std::vector<double>> near(g.nodes.size() - measured);
      for (const SkeletonDistance& d : distance)
        if (d.node >= 0 && static_cast<std::size_t>(d.node) >= measured)
          near[static_cast<std::size_t>(d.node) - measured].push_back(d.sqr_distance);
      surface.resize(g.nodes.size());
      for (std::size_t v = measured; v < g.nodes.size(); ++v) {
        std::vector<double>& x = near[v - measured];
        if (x.size() >= kMinSurfacePoints) {
          const auto at = static_cast<std::size_t>(kSurfaceQuantile * static_cast<double>(x.size()));
          std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(at), x.end());
          surface[v] = std::sqrt(x[at]);
        } else {
          surface[v] = radius[v];
        }
      }
      measured = g.nodes.size();
    }
    std::vector<int> residual;
    std::vector<SkeletonDistance> residual_distance;
    Points residual_points;
    for (std::size_t k = 0; k < distance.size(); ++k) {
      const SkeletonDistance& d = distance[k];
      if (d.node >= 0 &&
          std::sqrt(d.sqr_distance) > kResidualRadii * surface[static_cast<std::size_t>(d.node)]) {
        residual.push_back(pointAt(k));
        residual_distance.push_back(d);
        residual_points.push_back(q[static_cast<std::size_t>(pointAt(k))]);
      }
    }
    candidates = residual; // an explained point stays explained: edges are only added
    if (residual.size() < kMinClusterPoints)
      break;
    // Clusters in the order of their first point (a component's label is its first member).
    const std::vector<int> label = linkedComponents(residual_points, kLinkRatio * h0);
    std::vector<int> group_of(residual.size(), -1);
    std::vector<std::vector<std::size_t>> groups;
    for (std::size_t k = 0; k < residual.size(); ++k) {
      const auto root = static_cast<std::size_t>(label[k]);
      if (group_of[root] < 0) {
        group_of[root] = static_cast<int>(groups.size());
        groups.emplace_back();
      }
      groups[static_cast<std::size_t>(group_of[root])].push_back(k);
    }
    std::vector<Limb> limbs;
    const std::vector<std::vector<int>> adj = adjacency(g);
    for (const std::vector<std::size_t>& group : groups) {
      if (group.size() < kMinClusterPoints)
        continue;
      std::vector<int> members;
      std::vector<SkeletonDistance> member_distance;
      for (const std::size_t k : group) {
        members.push_back(residual[k]);
        member_distance.push_back(residual_distance[k]);
      }
      const auto reused = std::count_if(members.begin(), members.end(),
                                        [&](int j) { return used[static_cast<std::size_t>(j)] != 0; });
      if (static_cast<double>(reused) > kMaxReusedFraction * static_cast<double>(members.size()))
        continue;
      const Limb limb = limbOf(members, member_distance, g, adj, surface, q, inside, h0);
      if (limb.from < 0)
        continue;
      limbs.push_back(limb);
      for (const int j : members)
        used[static_cast<std::size_t>(j)] = 1;
    }
    if (limbs.empty())
      break;
    // The new branches, each with a copy of the node it grows from, re-centred on their own
    // so that the skeleton's other nodes keep their places.
    Graph fresh;
    std::vector<double> fresh_radius;
    std::vector<std::pair<int, std::size_t>> placed; // (fresh node, node of g) of new nodes
    for (const Limb& limb : limbs) {
      const Eigen::Vector3d origin = g.nodes[static_cast<std::size_t>(limb.from)];
      const double r_from = radius[static_cast<std::size_t>(limb.from)];
      const int segments =
          std::max(1, static_cast<int>(std::ceil((limb.end - origin).norm() / node_spacing)));
      const int root = static_cast<int>(fresh.nodes.size());
      fresh.nodes.push_back(origin);
      fresh_radius.push_back(r_from);
      const int inner =
          layChainInnerNodes(fresh, fresh_radius, root, origin, r_from, limb.end, limb.radius, segments);
      const int last = static_cast<int>(fresh.nodes.size());
      fresh.nodes.push_back(limb.end);
      fresh_radius.push_back(limb.radius);
      fresh.edges.push_back({inner, last});
      // The fresh nodes after the root become nodes of g, linked as in fresh.
      const auto base = g.nodes.size();
      for (int v = root + 1; v <= last; ++v) {
        placed.emplace_back(v, g.nodes.size());
        g.nodes.push_back(fresh.nodes[static_cast<std::size_t>(v)]);
        radius.push_back(fresh_radius[static_cast<std::size_t>(v)]);
      }
      g.edges.push_back({limb.from, static_cast<int>(base)});
      for (std::size_t k = base; k + 1 < g.nodes.size(); ++k)
        g.edges.push_back({static_cast<int>(k), static_cast<int>(k + 1)});
      ++added;
    }
    recenterSkeleton(fresh, fresh_radius, q, search, min_scale, RecenteringOptions{}, threads);
    for (const auto& [v, w] : placed) {
      g.nodes[w] = fresh.nodes[static_cast<std::size_t>(v)];
      radius[w] = fresh_radius[static_cast<std::size_t>(v)];
    }
  }
  return added;
}

} // namespace l1skeleton
} // namespace pcl
