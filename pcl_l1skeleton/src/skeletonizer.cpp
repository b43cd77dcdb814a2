/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/branches/branch_growth.h>
#include <pcl_l1skeleton/common/order_statistics.h>
#include <pcl_l1skeleton/common/sample_budget.h>
#include <pcl_l1skeleton/common/sample_draw.h>
#include <pcl_l1skeleton/common/sample_state.h>
#include <pcl_l1skeleton/contraction/contraction_stage.h>
#include <pcl_l1skeleton/contraction/density_weights.h>
#include <pcl_l1skeleton/contraction/point_levels.h>
#include <pcl_l1skeleton/contraction/stage_radius.h>
#include <pcl_l1skeleton/graph/branch_resampling.h>
#include <pcl_l1skeleton/graph/cycle_support.h>
#include <pcl_l1skeleton/graph/facing_ends.h>
#include <pcl_l1skeleton/graph/graph_cleanup.h>
#include <pcl_l1skeleton/graph/inside_test.h>
#include <pcl_l1skeleton/graph/junction_refinement.h>
#include <pcl_l1skeleton/graph/residual_branches.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/spanning_skeleton.h>
#include <pcl_l1skeleton/graph/surface_adjacency.h>
#include <pcl_l1skeleton/graph/tube_tracking.h>
#include <pcl_l1skeleton/graph/uncovered_tubes.h>
#include <pcl_l1skeleton/recentering/recenter_skeleton.h>
#include <pcl_l1skeleton/skeletonizer.h>


#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <utility>
#include <pcl/console/print.h>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// Density weights follow the paper down to this many times below the median density; below
// that a point is taken for an outlier and its weight falls with its density.
constexpr double kDensityFloorRatio = 4.0;
// The contraction at radius h reads a subset of Q with about this many points per
// neighbourhood (PointLevels); below it, the whole input.
constexpr double kTargetNeighbors = 400.0;
// Joints collapse bridge points closer than this fraction of h (Section 4.2, rule i).
constexpr double kJointRatio = 0.5;
// Nodes of the final skeleton are spaced at this fraction of h0 along each branch.
constexpr double kNodeSpacingRatio = 0.5;
// Smoothing passes of each branch after down-sampling (1/4, 1/2, 1/4 weights).
constexpr int kSmoothingPasses = 3;
// Cycles shorter than this many local radii are knots around a junction, not holes.
constexpr double kShortCycleFactor = 6.0;
// Spurs shorter than this many junction radii are surface bumps, not limbs.
constexpr double kSpurFactor = 1.5;
// Junctions joined by less than this many local radii (one tube diameter) are one junction:
// where several limbs meet (a star's eight arms), the tracing ends each limb at its own
// point around the joint, and one radius left them as a knot of 3-6 junctions. Over 8 seeds
// of the 20K report the one-view star passed 3 times instead of 0 and 255 of 384 cases
// passed instead of 253 (the clean figure and the fully degraded ladder lost one each).
constexpr double kJunctionMergeFactor = 2.0;
// An input point farther than this many node radii (plus h0/2) from its node is an outlier.
constexpr double kOutlierRadiusFactor = 2.0;
// The smallest scale of the re-centering's fits, as a fraction of h0 (recenterSkeleton's
// min_scale): a section takes the points within twice max(min_scale, 1.5 local radii) of its
// node, so it reaches h0 or 3 local radii, whichever is more. With h0 itself it reached 2 h0,
// 6 radii of the 20K ladder's rods: on the fully degraded ladder and helix the sections took
// in other parts and the outliers of a flat bounding box, the fits were refused or pulled,
// and the nodes stayed on the seen side of one-sided scans (centring 0.76 and 0.61 of the
// radius). With h0 / 2, over 8 seeds of the
// 20K report: 277 of 384 cases pass instead of 265 (15 up, 3 down), median centring 0.061
// instead of 0.103.
constexpr double kRecenteringScaleRatio = 0.5;
// Two nodes are candidates for an edge when at least this many pairs of their input points
// touch (one pair may be an outlier).
constexpr int kMinContacts = 2;

struct Frame
{
  double d_bb = 0.0;
};

double
boundingBoxDiagonal(const Points& q)
{
  Eigen::Vector3d lo = q.front(), hi = q.front();
  for (const auto& p : q) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

int
countRemoved(const SampleState& s)
{
  return static_cast<int>(std::count(s.label.begin(), s.label.end(), SampleLabel::Removed));
}

// The graph of frozen samples and bridges with their links (Section 4.2).
Graph
assembleSampleGraph(const SampleState& s, std::vector<int>& sample_of_node)
{
  Graph g;
  std::vector<int> node_of(s.size(), -1);
  sample_of_node.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool keep = s.label[i] == SampleLabel::Branch ||
                      (s.label[i] == SampleLabel::Bridge && s.links.degree(static_cast<int>(i)) > 0);
    if (!keep)
      continue;
    node_of[i] = static_cast<int>(g.nodes.size());
    g.nodes.push_back(s.x[i]);
    sample_of_node.push_back(static_cast<int>(i));
  }
  for (const auto& e : s.links.edges()) {
    const int a = node_of[static_cast<std::size_t>(e[0])], b = node_of[static_cast<std::size_t>(e[1])];
    if (a >= 0 && b >= 0)
      g.edges.push_back({a, b});
  }
  normalizeEdges(g);
  return g;
}

// Keep only nodes with edges (or the single node of an edgeless skeleton), carrying the
// per-node scales along.
Graph
compact(const Graph& g, NodeScales& scales)
{
  const auto degree = nodeDegrees(g);
  std::vector<char> keep(g.nodes.size(), 0);
  for (std::size_t i = 0; i < g.nodes.size(); ++i)
    keep[i] = degree[i] > 0;
  std::vector<int> map;
  Graph out = keepNodes(g, keep, &map);
  NodeScales next;
  for (std::size_t i = 0; i < g.nodes.size(); ++i)
    if (map[i] >= 0) {
      next.radius.push_back(scales.radius[i]);
      next.h.push_back(scales.h[i]);
    }
  scales = std::move(next);
  return out;
}

// Limit of the distance from an input point to its node: farther, the point is an outlier.
std::vector<double>
outlierLimits(const std::vector<double>& radius, double h0)
{
  std::vector<double> limit(radius.size());
  for (std::size_t v = 0; v < radius.size(); ++v)
    limit[v] = kOutlierRadiusFactor * radius[v] + 0.5 * h0;
  return limit;
}

// Cell of the grid over the nodes in which every input point looks for its nearest node.
// Any cell gives the same answer, not at the same cost. The nodes lie on curves about h0 / 2
// apart, so most cells are empty, and a point's nearest node is about a node radius away,
// farther where the skeleton has no branch: each row of cells the growing search ball
// crosses costs a lookup, each node inside it a distance. Measured on the 1M-point noisy
// tree (single thread, all points): cells of h0 / 2 took 4.4 s, h0 1.2 s, 2 h0 0.86 s and
// 4 h0 1.0 s; on the 100K torus, whose nodes are 1.3 h0 from its surface, 2 h0 was best too.
// So 2 h0, or the median node radius where the shape is thicker than that.
double
nodeQueryCell(const std::vector<double>& radius, double h0)
{
  std::vector<double> r;
  for (const double x : radius)
    if (std::isfinite(x) && x > 0.0)
      r.push_back(x);
  return std::max(2.0 * h0, upperMedian(std::move(r), 0.0));
}
} // namespace

bool
skeletonize(const Points& q,
            const NeighborSearch& search,
            const Parameters& p,
            const StateCallback& observer,
            SkeletonizerResult& result,
            std::string& error)
{
  result = SkeletonizerResult{};
  error = p.validate();
  if (!error.empty())
    return false;
  if (q.size() < 2) {
    error = "the cloud needs at least two finite points, it has " + std::to_string(q.size());
    return false;
  }
  const double d_bb = boundingBoxDiagonal(q);
  if (!(d_bb > 0.0) || !std::isfinite(d_bb)) {
    error = "all points coincide: the cloud has no extent to skeletonize";
    return false;
  }
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  };
  const auto t_start = Clock::now();
  const auto n = static_cast<double>(q.size());
  const double h0 =
      p.initial_radius > 0.0 ? p.initial_radius : p.initial_radius_factor * d_bb / std::cbrt(n);
  const double dh = p.growth_ratio * h0;
  result.h0 = h0;

  // Section 4.3: density weights, computed once at h_d.
  auto t_phase = Clock::now();
  std::vector<double> weights =
      p.density_weighting
          ? outlierSafeWeights(computeDensities(q, p.density_radius_ratio * h0, p.threads),
                               kDensityFloorRatio)
          : std::vector<double>{};
  result.times.density = seconds(t_phase);

  // Random samples X (Section 3).
  const std::size_t m = sampleCount(p, q.size());
  // Branch detection smooths sigma over as much of the surface as the paper's K does at its
  // ratio, however many samples the minimum adds.
  Parameters detection = p;
  detection.sigma_smoothing_k = sigmaSmoothingK(p, q.size());
  Points start;
  for (const int j : drawSamples(q.size(), m, p.seed))
    start.push_back(q[static_cast<std::size_t>(j)]);
  SampleState s(start);
  result.samples = static_cast<int>(m);

  // Section 4.2: contraction with growing neighbourhoods, each stage on the coarsest
  // nested subset of Q that still fills a neighbourhood.
  auto levels = std::make_unique<const PointLevels>(q, weights, search, p.seed);
  double h = h0;
  for (int stage = 0; stage < p.max_stages; ++stage) {
    if (stage > 0)
      h = nextStageRadius(h, h0, dh, p.min_relative_growth, stage);
    if (stage > 0 && h > d_bb)
      break;
    const auto notify = [&](int iteration, bool end) {
      if (observer)
        observer(s.x, s.label, h, stage, iteration, end);
    };
    t_phase = Clock::now();
    Points moving_positions;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.isMoving(i))
        moving_positions.push_back(s.x[i]);
    const int level = levels->levelFor(moving_positions, h, kTargetNeighbors, p.threads);
    const int removed_before = countRemoved(s);
    const int iterations = contractAtRadius(levels->points(level), levels->weights(level), s, h, p,
                                            [&](int it) { notify(it, false); });
    const int thinned = countRemoved(s) - removed_before;
    result.times.contraction += seconds(t_phase);
    result.iterations += iterations;
    t_phase = Clock::now();
    const int nb = detectBranches(s, h, detection);
    const int nbr = selectBridgePoints(s, h);
    const int nj = collapseBridgesIntoJoints(s, kJointRatio * h, h);
    const int nr = removeStraySamples(s, h, p.threads);
    PCL_DEBUG("[pcl::L1MedialSkeleton] stage %d h=%g (input level %d): %d iterations, %d "
              "samples thinned, %d branches, %d bridges, %d joints, %d samples removed\n",
              stage, h, level, iterations, thinned, nb, nbr, nj, nr);
    result.times.branches += seconds(t_phase);
    result.stages = stage + 1;
    result.h_final = h; // the loop may stop at a radius it does not run
    notify(iterations, true);
    // Fewer moving samples than a branch needs can never form one (the paper stops when
    // all are branch points; a lone bridge would otherwise keep the loop going to d_bb).
    int moving = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      moving += s.isMoving(i) ? 1 : 0;
    if (moving < p.min_branch_size)
      break;
  }
  // The nested subsets of Q (about one more copy of it) and the density weights serve the
  // contraction only: freed here, they do not add to the graph phase's own per-point arrays.
  levels.reset();
  std::vector<double>().swap(weights);

  // The explicit graph: chains, bridges and joints, then the clean-up rules.
  t_phase = Clock::now();
  std::vector<int> sample_of_node;
  Graph g = assembleSampleGraph(s, sample_of_node);
  if (g.edges.empty()) {
    error = "no branch was found at any neighbourhood size: the cloud has no curve-like "
            "structure (too few points, or a blob or a flat sheet)";
    return false;
  }
  const InsideTest inside(search);
  NodeScales scales;
  for (std::size_t v = 0; v < g.nodes.size(); ++v) {
    scales.radius.push_back(inside.localRadius(g.nodes[v]));
    const double fh = s.frozen_h[static_cast<std::size_t>(sample_of_node[v])];
    scales.h.push_back(fh > 0.0 ? fh : h);
  }

  // Connectivity from the data: nodes whose surface points touch are candidates, next to
  // the chains, bridges and joints of the contraction; a spanning forest of them plus the
  // edges that close real holes is the skeleton's topology.
  std::vector<Edge> candidates = g.edges;
  { // the map serves the contacts only (its nodes are about to change): freed after them
    const std::vector<int> node_of_point =
        assignPointsToNodes(q, g.nodes, outlierLimits(scales.radius, h0),
                            nodeQueryCell(scales.radius, h0), p.threads);
    for (const auto& c : surfaceContacts(q, node_of_point, p.density_radius_ratio * h0, p.threads))
      if (c.count >= kMinContacts)
        candidates.push_back(c.nodes);
  }
  // A hole smaller than the neighbourhood it formed in cannot be told from the gap that
  // tracing leaves around a junction: the scale of a node is max(radius, h/2).
  std::vector<double> hole_scale(g.nodes.size());
  for (std::size_t v = 0; v < g.nodes.size(); ++v)
    hole_scale[v] = holeScale(scales, v);
  const auto segment_inside = [&](int a, int b) {
    return segmentInsideBetween(inside, g, scales, a, b);
  };
  g.edges = spanningSkeleton(g.nodes, candidates, hole_scale, kShortCycleFactor, segment_inside);
  const auto report = [&](const char* step) {
    std::vector<int> comp;
    PCL_DEBUG("[pcl::L1MedialSkeleton] %s: %zu nodes, %zu edges, %d components, %d loops\n", step,
              g.nodes.size(), g.edges.size(), connectedComponents(g, comp), independentLoops(g));
  };
  report("spanning forest");
  mergeCloseJunctions(g, scales, kJunctionMergeFactor);
  pruneShortSpurs(g, scales, kSpurFactor);
  g = compact(g, scales);
  report("junctions merged, spurs pruned");
  connectComponents(g, scales, inside, kShortCycleFactor);
  // What is still apart may be apart only in the data: pieces of one branch on either side
  // of what the scanner did not see.
  joinFacingEnds(g, scales, kShortCycleFactor);
  // And an end may run into another branch across a stretch that the data covers but the
  // tracing left empty (a thinly scanned corner or T).
  joinEndsToBranches(g, scales, inside, kShortCycleFactor);
  // What the straight joins could not follow, the tubes' cross-sections may: a gap along a
  // curved tube scanned thinly (whose chord leaves the tube), or a thinly scanned corner.
  joinEndsAlongTubes(g, scales, q, search, inside, kRecenteringScaleRatio * h0, kShortCycleFactor);
  dropSmallComponents(g, p.min_branch_size);
  g = compact(g, scales);
  report("components joined");
  refineJunctions(g, scales, inside);
  extendTips(g, scales, q, search);
  dropDoubledTips(g, scales, kShortCycleFactor);
  g = compact(g, scales);
  // The contraction may lay a chain across the gap between two tubes side by side (the
  // coils of a helix, thinly scanned): a false loop, which the data around it cross.
  if (cutUnsupportedCycleChains(g, scales.radius, q, search) > 0) {
    g = compact(g, scales);
    report("chains across the data cut");
  }
  if (g.edges.empty()) {
    error = "the branches found were all too small to form a skeleton";
    return false;
  }

  // Section 4.2, last step: per-branch down-sampling and smoothing.
  g = resampleBranches(g, kNodeSpacingRatio * h0, kSmoothingPasses);

  result.radius.resize(g.nodes.size());
  for (std::size_t v = 0; v < g.nodes.size(); ++v)
    result.radius[v] = inside.localRadius(g.nodes[v]);
  result.times.graph = seconds(t_phase);
  // Section 4.4: re-centering, which also measures the thickness.
  t_phase = Clock::now();
  if (p.recentering)
    recenterSkeleton(g, result.radius, q, search, kRecenteringScaleRatio * h0, RecenteringOptions{},
                     p.threads);
  result.times.recentering = seconds(t_phase);
  // Pieces still apart on either side of a stretch the scanner did not see: with their ends
  // now on the axes, they may face each other where before their off-centre ends did not
  // (the one-view helix of the report, where a coil hides part of the one behind it). The
  // scale is h0, every node's smallest, so a join reaches no farther than the first ones.
  if (p.recentering)
    joinFacingPieces(g, result.radius, h0, kNodeSpacingRatio * h0);
  std::vector<NearestNode> nearest =
      nearestNodes(q, g.nodes, nodeQueryCell(result.radius, h0), p.threads);
  result.point_to_node = nodesWithinLimits(nearest, outlierLimits(result.radius, h0));
  // A tube that the contraction left without samples (sparse in a non-uniform scan) has
  // its points assigned to no node: a straight one gets a chain of its own.
  const int tubes = recoverUncoveredTubes(g, result.radius, result.point_to_node, q, inside, h0,
                                          kNodeSpacingRatio * h0);
  // A limb a few radii long (a twig) never formed a branch in the contraction: the points of
  // its far part lie farther from every edge than any tube's own surface.
  const int limbs = recoverResidualBranches(g, result.radius, q, search, inside, h0,
                                            kNodeSpacingRatio * h0,
                                            kRecenteringScaleRatio * h0, p.threads,
                                            tubes == 0 ? std::move(nearest)
                                                       : std::vector<NearestNode>{});
  std::vector<NearestNode>().swap(nearest); // moved from, or unused after a new tube
  PCL_DEBUG("[pcl::L1MedialSkeleton] %d uncovered tubes and %d residual limbs recovered\n", tubes,
            limbs);
  if (tubes + limbs > 0)
    result.point_to_node = assignPointsToNodes(q, g.nodes, outlierLimits(result.radius, h0),
                                               nodeQueryCell(result.radius, h0), p.threads);
  result.num_branches = classifyNodes(g, result.type, result.branch);
  result.graph = std::move(g);
  result.times.total = seconds(t_start);
  return true;
}

} // namespace l1skeleton
} // namespace pcl
