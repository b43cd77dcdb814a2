/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/evaluation/segment_grid.h>
#include "truth_graph.h"
#include <pcl_l1skeleton/common/order_statistics.h>
#include <pcl_l1skeleton/evaluation/skeleton_metrics.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <utility>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
namespace
{
using detail::EdgeList;
using detail::nodeRadii;
using detail::position;
using detail::structuralEdges;

// Both graphs together are never sampled more finely than this many samples, so that a
// truth with tiny (or no) radii cannot make the evaluation run for ever.
constexpr double kMaxSamples = 1e6;

/** The edges with finite end points, as segments, with the radii at their ends. */
struct Segments
{
  std::vector<Eigen::Vector3d> starts, ends;
  std::vector<double> start_radius, end_radius;
  double length = 0.0;

  double
  radiusAt(int segment, double t) const
  {
    const auto s = static_cast<std::size_t>(segment);
    return start_radius[s] + t * (end_radius[s] - start_radius[s]);
  }
};

Segments
segmentsOf(const CurveSkeleton& graph, const EdgeList& edges, const std::vector<double>& radii)
{
  Segments segments;
  for (const auto& [a, b] : edges) {
    const Eigen::Vector3d pa = position(graph, a), pb = position(graph, b);
    if (!pa.allFinite() || !pb.allFinite())
      continue;
    segments.starts.push_back(pa);
    segments.ends.push_back(pb);
    segments.start_radius.push_back(radii[static_cast<std::size_t>(a)]);
    segments.end_radius.push_back(radii[static_cast<std::size_t>(b)]);
    segments.length += (pb - pa).norm();
  }
  return segments;
}

/** Calls visit(segment, t, point, weight) at the midpoints of the equal pieces, at most
 *  spacing long, of every segment of positive length; the weights sum to the length. */
template <typename Visit>
void
forEachSample(const Segments& segments, double spacing, Visit visit)
{
  for (std::size_t s = 0; s < segments.starts.size(); ++s) {
    const Eigen::Vector3d d = segments.ends[s] - segments.starts[s];
    const double length = d.norm();
    if (!(length > 0.0))
      continue;
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    for (int k = 0; k < pieces; ++k) {
      const double t = (k + 0.5) / pieces;
      visit(static_cast<int>(s), t, Eigen::Vector3d(segments.starts[s] + t * d), length / pieces);
    }
  }
}

/** Smallest value whose cumulative weight reaches q of the total; NaN for no value. */
double
weightedQuantile(std::vector<std::pair<double, double>> values, double q)
{
  if (values.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  double total = 0.0;
  for (const auto& v : values)
    total += v.second;
  double cumulative = 0.0;
  for (const auto& [value, weight] : values) {
    cumulative += weight;
    if (cumulative >= q * total)
      return value;
  }
  return values.back().first;
}

int
findRoot(std::vector<int>& parent, int i)
{
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

struct GraphCounts
{
  int components = 0, loops = 0, junctions = 0, ends = 0;
};

/** Components, loops, ends and merged junctions; radius_at(node) is the local truth radius
 *  at a junction node. */
template <typename RadiusAt>
GraphCounts
graphCounts(const CurveSkeleton& graph, const EdgeList& edges, RadiusAt radius_at)
{
  GraphCounts counts;
  const std::size_t num_nodes = graph.nodes.size();
  using UndirectedGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  UndirectedGraph g(num_nodes);
  std::vector<int> degree(num_nodes, 0);
  for (const auto& [a, b] : edges) {
    boost::add_edge(static_cast<std::size_t>(a), static_cast<std::size_t>(b), g);
    ++degree[static_cast<std::size_t>(a)];
    ++degree[static_cast<std::size_t>(b)];
  }
  if (num_nodes > 0) {
    std::vector<int> component(num_nodes);
    counts.components = static_cast<int>(boost::connected_components(g, component.data()));
  }
  // Cycle rank of the graph: independent loops.
  counts.loops = static_cast<int>(edges.size()) - static_cast<int>(num_nodes) + counts.components;
  counts.ends = static_cast<int>(std::count(degree.begin(), degree.end(), 1));

  // A junction seen as two or three close nodes (a common artefact) is one junction: merge
  // the junctions closer than the local radius, transitively.
  struct Junction
  {
    Eigen::Vector3d p;
    double radius;
  };
  std::vector<Junction> junctions;
  int unplaced = 0; // junctions without a finite position: each one counts alone
  for (std::size_t i = 0; i < num_nodes; ++i)
    if (degree[i] >= 3) {
      const Eigen::Vector3d p = position(graph, static_cast<int>(i));
      if (p.allFinite())
        junctions.push_back({p, radius_at(p, static_cast<int>(i))});
      else
        ++unplaced;
    }
  // Sorted along x, a pair can only merge when their x differ by less than the largest radius.
  std::sort(junctions.begin(), junctions.end(), [](const Junction& a, const Junction& b) {
    return a.p.x() < b.p.x();
  });
  double max_radius = 0.0;
  for (const Junction& j : junctions)
    max_radius = std::max(max_radius, j.radius);
  std::vector<int> parent(junctions.size());
  std::iota(parent.begin(), parent.end(), 0);
  int groups = static_cast<int>(junctions.size());
  for (std::size_t i = 0; i < junctions.size(); ++i)
    for (std::size_t j = i + 1;
         j < junctions.size() && junctions[j].p.x() - junctions[i].p.x() < max_radius;
         ++j) {
      const double reach = std::max(junctions[i].radius, junctions[j].radius);
      if ((junctions[j].p - junctions[i].p).norm() >= reach)
        continue;
      const int ri = findRoot(parent, static_cast<int>(i));
      const int rj = findRoot(parent, static_cast<int>(j));
      if (ri != rj) {
        parent[static_cast<std::size_t>(std::max(ri, rj))] = std::min(ri, rj);
        --groups;
      }
    }
  counts.junctions = groups + unplaced;
  return counts;
}

std::string
formatNumber(double value)
{
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}
} // namespace

bool
validOptions(const MetricsOptions& options, std::string* why)
{
  std::string message;
  if (!(std::isfinite(options.tolerance_factor) && options.tolerance_factor >= 0.0))
    message = "tolerance_factor must be finite and >= 0 (got " +
              formatNumber(options.tolerance_factor) + ")";
  else if (!(std::isfinite(options.sample_spacing_ratio) && options.sample_spacing_ratio > 0.0))
    message = "sample_spacing_ratio must be finite and > 0 (got " +
              formatNumber(options.sample_spacing_ratio) + ")";
  if (why)
    *why = message;
  return message.empty();
}

SkeletonMetrics
evaluate(const CurveSkeleton& skeleton, const CurveSkeleton& truth, const MetricsOptions& options)
{
  SkeletonMetrics metrics;
  const EdgeList skeleton_edges = structuralEdges(skeleton);
  const EdgeList truth_edges = structuralEdges(truth);
  const std::vector<double> truth_radii = nodeRadii(truth);
  const Segments skeleton_segments =
      segmentsOf(skeleton, skeleton_edges, std::vector<double>(skeleton.nodes.size(), 0.0));
  const Segments truth_segments = segmentsOf(truth, truth_edges, truth_radii);
  metrics.skeleton_length = skeleton_segments.length;
  metrics.truth_length = truth_segments.length;

  SegmentGrid truth_grid;
  truth_grid.build(truth_segments.starts, truth_segments.ends);
  double max_truth_radius = 0.0;
  for (const double r : truth_radii)
    max_truth_radius = std::max(max_truth_radius, r);
  // The local radius of the shape at p: the radius at the truth point closest to p, or,
  // where p lies in several tubes (joints), that of the thickest one, with each tube's
  // radius scaled by `scale` for the containment test. Inside a thick tube the shape is
  // that thick, and its medial axis leaves the axis of a thinner tube that enters it (an
  // arm in a torso): the tolerance there is the thick tube's. Both scales from one query:
  // first = scale 1 (centring, junctions), second = scale `scale` (tolerance).
  std::vector<SegmentGrid::Hit> hits;
  const auto local_radii = [&](const Eigen::Vector3d& p, const SegmentGrid::Hit& nearest,
                               double scale) {
    const double own =
        nearest.segment < 0 ? 0.0 : truth_segments.radiusAt(nearest.segment, nearest.t);
    std::pair<double, double> radii(own, own);
    truth_grid.within(p, std::max(1.0, scale) * max_truth_radius, hits);
    for (const SegmentGrid::Hit& hit : hits) {
      const double r = truth_segments.radiusAt(hit.segment, hit.t);
      if (hit.sqr_distance <= r * r)
        radii.first = std::max(radii.first, r);
      if (hit.sqr_distance <= scale * scale * r * r)
        radii.second = std::max(radii.second, r);
    }
    return radii;
  };
  const auto truth_radius_near = [&](const Eigen::Vector3d& p, int) {
    return local_radii(p, truth_grid.nearest(p), 1.0).first;
  };
  const GraphCounts counts = graphCounts(skeleton, skeleton_edges, truth_radius_near);
  const GraphCounts truth_counts = graphCounts(
      truth, truth_edges, [&](const Eigen::Vector3d&, int node) {
        return truth_radii[static_cast<std::size_t>(node)];
      });
  metrics.components = counts.components;
  metrics.loops = counts.loops;
  metrics.junctions = counts.junctions;
  metrics.ends = counts.ends;
  metrics.truth_components = truth_counts.components;
  metrics.truth_loops = truth_counts.loops;
  metrics.truth_junctions = truth_counts.junctions;
  metrics.truth_ends = truth_counts.ends;

  if (!validOptions(options, nullptr)) {
    metrics.coverage = metrics.precision = std::numeric_limits<double>::quiet_NaN();
    return metrics;
  }

  const double median_radius = upperMedian(truth_radii, 0.0);
  const double total_length = metrics.skeleton_length + metrics.truth_length;
  double spacing = std::max(options.sample_spacing_ratio * median_radius, total_length / kMaxSamples);
  if (!(spacing > 0.0))
    spacing = 1.0; // nothing of positive length to sample

  const double factor = options.tolerance_factor;
  SegmentGrid skeleton_grid;
  skeleton_grid.build(skeleton_segments.starts, skeleton_segments.ends);
  double covered = 0.0;
  forEachSample(truth_segments, spacing,
                [&](int segment, double t, const Eigen::Vector3d& p, double weight) {
                  const SegmentGrid::Hit self{segment, t, 0.0};
                  const double tolerance = factor * local_radii(p, self, factor).second;
                  const SegmentGrid::Hit hit = skeleton_grid.nearest(p);
                  if (hit.segment >= 0 && hit.sqr_distance <= tolerance * tolerance)
                    covered += weight;
                });

  double precise = 0.0;
  std::vector<std::pair<double, double>> centring;
  forEachSample(skeleton_segments, spacing,
                [&](int, double, const Eigen::Vector3d& p, double weight) {
                  const SegmentGrid::Hit hit = truth_grid.nearest(p);
                  if (hit.segment < 0) {
                    centring.emplace_back(std::numeric_limits<double>::infinity(), weight);
                    return;
                  }
                  const auto [radius, tolerance_radius] = local_radii(p, hit, factor);
                  const double tolerance = factor * tolerance_radius;
                  if (hit.sqr_distance <= tolerance * tolerance)
                    precise += weight;
                  const double distance = std::sqrt(hit.sqr_distance);
                  centring.emplace_back(radius > 0.0 ? distance / radius
                                        : distance == 0.0
                                            ? 0.0
                                            : std::numeric_limits<double>::infinity(),
                                        weight);
                });

  // Fractions of the sampled length, which equals the total up to rounding.
  metrics.coverage = metrics.truth_length > 0.0 ? covered / metrics.truth_length : 0.0;
  metrics.precision = metrics.skeleton_length > 0.0 ? precise / metrics.skeleton_length : 0.0;
  metrics.centring_median = weightedQuantile(centring, 0.5);
  metrics.centring_p95 = weightedQuantile(centring, 0.95);
  return metrics;
}

bool
passes(const SkeletonMetrics& metrics, std::string* why)
{
  std::string reasons;
  const auto fail = [&reasons](const std::string& reason) {
    reasons += (reasons.empty() ? "" : "; ") + reason;
  };
  if (metrics.truth_components == 1 && metrics.components != 1)
    fail("the skeleton has " + std::to_string(metrics.components) +
         " components, the truth 1");
  if (metrics.loops != metrics.truth_loops)
    fail("the skeleton has " + std::to_string(metrics.loops) + " loops, the truth " +
         std::to_string(metrics.truth_loops));
  // Negated comparisons so that NaN scores fail.
  if (!(metrics.coverage >= kPassMinCoverage))
    fail("coverage " + formatNumber(metrics.coverage) + " < " + formatNumber(kPassMinCoverage));
  if (!(metrics.precision >= kPassMinPrecision))
    fail("precision " + formatNumber(metrics.precision) + " < " +
         formatNumber(kPassMinPrecision));
  if (why)
    *why = reasons;
  return reasons.empty();
}

} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
