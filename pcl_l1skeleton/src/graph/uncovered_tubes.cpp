/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/uncovered_tubes.h>
#include <pcl_l1skeleton/common/order_statistics.h>
#include <pcl_l1skeleton/common/principal_axes.h>
#include <pcl_l1skeleton/common/linked_components.h>
#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/graph/straight_chain.h>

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
// Uncovered points this close (in h0) belong to one cluster: a sparse tube's surface
// points are far closer than that to one another, the gaps between parts of the shape wider.
constexpr double kLinkRatio = 0.5;
// Fewest points of a cluster worth a look (fewer are outliers or scraps of a surface).
constexpr std::size_t kMinClusterPoints = 30;
// The shape of a straight tube's surface (isStraightTube). On the 20K report's scans the
// tube a non-uniform cube scan left without skeleton has a radial spread of 0.05, while
// the clusters of outliers (0.22 and more) and of one-sided strips (0.28 and more, and
// roundness 0.49 or less) are far from 0.15.
constexpr double kMinLengthRatio = 2.0;
constexpr double kMaxElongation = 0.3;
constexpr double kMinRoundness = 0.6;
constexpr double kMaxRadialSpread = 0.15;
// A chain end joins a node within kJoinReachRatio h0 plus kJoinRadii of its radii: the
// cluster's extremes lie about the node's assignment limit (2 radii plus h0 / 2) from it.
constexpr double kJoinReachRatio = 2.0;
constexpr double kJoinRadii = 3.0;
} // namespace

UncoveredCluster
describeCluster(std::vector<int> members, const Points& q)
{
  UncoveredCluster c;
  c.points = std::move(members);
  const PrincipalAxes pa = principalAxes(q, c.points);
  // The covariance's eigenvalues: the scatter's over the count.
  const Eigen::Vector3d lambda =
      (pa.eigenvalues / static_cast<double>(c.points.size())).cwiseMax(0.0); // ascending
  c.centroid = pa.centroid;
  c.axis = pa.axes.col(2);
  c.elongation = lambda(2) > 0.0 ? std::sqrt(lambda(1) / lambda(2)) : 1.0;
  c.roundness = lambda(1) > 0.0 ? std::sqrt(lambda(0) / lambda(1)) : 0.0;
  std::vector<double> rho;
  rho.reserve(c.points.size());
  c.t_min = std::numeric_limits<double>::infinity();
  c.t_max = -c.t_min;
  for (const int i : c.points) {
    const Eigen::Vector3d d = q[static_cast<std::size_t>(i)] - c.centroid;
    const double t = d.dot(c.axis);
    c.t_min = std::min(c.t_min, t);
    c.t_max = std::max(c.t_max, t);
    rho.push_back((d - t * c.axis).norm());
  }
  c.tube_radius = upperMedian(rho, 0.0);
  if (c.tube_radius > 0.0) {
    for (double& r : rho)
      r = std::abs(r - c.tube_radius);
    c.radial_spread = upperMedian(std::move(rho), 0.0) / c.tube_radius;
  }
  return c;
}

std::vector<UncoveredCluster>
uncoveredClusters(const std::vector<int>& node_of_point, const Points& q, double link)
{
  std::vector<UncoveredCluster> clusters;
  std::vector<int> uncovered;
  Points uncovered_points;
  for (std::size_t j = 0; j < q.size() && j < node_of_point.size(); ++j)
    if (node_of_point[j] < 0 && q[j].allFinite()) {
      uncovered.push_back(static_cast<int>(j));
      uncovered_points.push_back(q[j]);
    }
  if (uncovered.size() < kMinClusterPoints || !(link > 0.0))
    return clusters;
  // Connected components of the uncovered points, linked within link, in the order of
  // their first point (a component's label is its smallest index, met first).
  const std::vector<int> label = linkedComponents(uncovered_points, link);
  std::vector<std::size_t> size_of(uncovered.size(), 0);
  for (const int r : label)
    ++size_of[static_cast<std::size_t>(r)];
  std::vector<int> group_of(uncovered.size(), -1);
  std::vector<std::vector<int>> members;
  for (std::size_t k = 0; k < uncovered.size(); ++k) {
    const auto r = static_cast<std::size_t>(label[k]);
    if (size_of[r] < kMinClusterPoints)
      continue;
    if (group_of[r] < 0) {
      group_of[r] = static_cast<int>(members.size());
      members.emplace_back();
      members.back().reserve(size_of[r]);
    }
    members[static_cast<std::size_t>(group_of[r])].push_back(uncovered[k]); // ascending
  }
  for (std::vector<int>& m : members)
    clusters.push_back(describeCluster(std::move(m), q));
  // Largest first; equal sizes in the order of their first point (the sort is stable).
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const UncoveredCluster& a, const UncoveredCluster& b) {
                     return a.points.size() > b.points.size();
                   });
  return clusters;
}

bool
isStraightTube(const UncoveredCluster& c, double h0)
{
  return c.t_max - c.t_min >= kMinLengthRatio * h0 && c.elongation <= kMaxElongation &&
         c.roundness >= kMinRoundness && c.tube_radius > 0.0 && c.radial_spread <= kMaxRadialSpread;
}

int
recoverUncoveredTubes(Graph& g,
                      std::vector<double>& radius,
                      const std::vector<int>& node_of_point,
                      const Points& q,
                      const InsideTest& inside,
                      double h0,
                      double node_spacing)
{
  if (!(h0 > 0.0) || !(node_spacing > 0.0))
    return 0;
  const std::vector<UncoveredCluster> clusters = uncoveredClusters(node_of_point, q, kLinkRatio * h0);
  if (clusters.empty())
    return 0;
  // The nodes a new chain may join: the skeleton's as it was, with edges.
  const std::size_t old_nodes = g.nodes.size();
  std::vector<int> joinable;
  {
    std::vector<char> has_edge(old_nodes, 0);
    for (const Edge& e : g.edges)
      has_edge[static_cast<std::size_t>(e[0])] = has_edge[static_cast<std::size_t>(e[1])] = 1;
    for (std::size_t v = 0; v < old_nodes; ++v)
      if (has_edge[v])
        joinable.push_back(static_cast<int>(v));
  }
  if (joinable.empty())
    return 0;
  Points joinable_points;
  for (const int v : joinable)
    joinable_points.push_back(g.nodes[static_cast<std::size_t>(v)]);
  UniformGrid grid;
  grid.build(joinable_points, 2.0 * h0);
  std::vector<int> idx;
  std::vector<double> d2;
  int added = 0;
  for (const UncoveredCluster& c : clusters) {
    if (!isStraightTube(c, h0))
      continue;
    const Eigen::Vector3d a = c.centroid + c.t_min * c.axis;
    const Eigen::Vector3d b = c.centroid + c.t_max * c.axis;
    // The node each end would join, or -1: the nearest one, unless it lies behind the end
    // (outward is the chain's direction there). A node behind it lies back towards the
    // chain's other end, and the edge would run back along the chain: a V, a false loop.
    const auto joinFor = [&](const Eigen::Vector3d& end, const Eigen::Vector3d& outward) {
      grid.nearestKSearch(end, 1, idx, d2);
      if (idx.empty())
        return -1;
      const int v = joinable[static_cast<std::size_t>(idx[0])];
      if ((g.nodes[static_cast<std::size_t>(v)] - end).dot(outward) < 0.0)
        return -1;
      const double r = radius[static_cast<std::size_t>(v)];
      const double reach = kJoinReachRatio * h0 + kJoinRadii * r;
      if (d2[0] > reach * reach)
        return -1;
      return inside.segmentInside(end, c.tube_radius, g.nodes[static_cast<std::size_t>(v)], r) ? v : -1;
    };
    const int join_a = joinFor(a, -c.axis), join_b = joinFor(b, c.axis);
    if (join_a < 0 && join_b < 0)
      continue;
    const double length = c.t_max - c.t_min;
    const int segments = std::max(1, static_cast<int>(std::ceil(length / node_spacing)));
    const int first = static_cast<int>(g.nodes.size());
    g.nodes.push_back(a);
    radius.push_back(c.tube_radius);
    const int inner = layChainInnerNodes(g, radius, first, a, c.tube_radius, b, c.tube_radius, segments);
    const int last = static_cast<int>(g.nodes.size());
    g.nodes.push_back(b);
    radius.push_back(c.tube_radius);
    g.edges.push_back({inner, last});
    if (join_a >= 0)
      g.edges.push_back({join_a, first});
    if (join_b >= 0 && join_b != join_a)
      g.edges.push_back({last, join_b});
    ++added;
  }
  return added;
}

} // namespace l1skeleton
} // namespace pcl
