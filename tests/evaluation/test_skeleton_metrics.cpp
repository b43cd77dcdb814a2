/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * evaluate() and passes() on hand-made graphs whose scores follow from their geometry, and
 * against a brute-force reference on random graphs.
 */
#include <pcl_l1skeleton/evaluation/skeleton_metrics.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

using pcl::CurveSkeleton;
using pcl::l1skeleton::evaluation::evaluate;
using pcl::l1skeleton::evaluation::MetricsOptions;
using pcl::l1skeleton::evaluation::passes;
using pcl::l1skeleton::evaluation::SkeletonMetrics;
using pcl::l1skeleton::evaluation::validOptions;

namespace
{
CurveSkeleton
graph(const std::vector<std::array<double, 3>>& points,
      const std::vector<std::pair<int, int>>& edges,
      const std::vector<float>& radii = {})
{
  CurveSkeleton g;
  for (const auto& p : points)
    g.nodes.push_back(pcl::PointXYZ(static_cast<float>(p[0]),
                                    static_cast<float>(p[1]),
                                    static_cast<float>(p[2])));
  for (const auto& [a, b] : edges) {
    pcl::Vertices e;
    e.vertices = {a, b};
    g.edges.push_back(e);
  }
  g.node_radius = radii;
  return g;
}

/** The truth of most tests: a straight tube of length 10 and radius 1 along x. */
CurveSkeleton
straightTruth()
{
  return graph({{0, 0, 0}, {10, 0, 0}}, {{0, 1}}, {1.0f, 1.0f});
}

/** A segment from (x0, y, 0) to (x1, y, 0). */
CurveSkeleton
segment(double x0, double x1, double y)
{
  return graph({{x0, y, 0}, {x1, y, 0}}, {{0, 1}});
}

// Every fraction is measured at the midpoints of pieces at most spacing long, so each
// change between inside and outside the tolerance costs at most one piece.
constexpr double kSpacing = 0.25; // default ratio 0.25 times the radius 1

/** A square of side 10 in the z = 0 plane, nodes 0..3, with the given edges. */
CurveSkeleton
square(const std::vector<std::pair<int, int>>& edges, const std::vector<float>& radii = {})
{
  return graph({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}}, edges, radii);
}
} // namespace

TEST(SkeletonMetrics, IdenticalSkeleton)
{
  // The same line, cut into 10 edges: the cut must not matter.
  std::vector<std::array<double, 3>> points;
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i <= 10; ++i) {
    points.push_back({static_cast<double>(i), 0, 0});
    if (i > 0)
      edges.emplace_back(i - 1, i);
  }
  const SkeletonMetrics m = evaluate(graph(points, edges), straightTruth(), MetricsOptions());
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  EXPECT_NEAR(m.centring_median, 0.0, 1e-12);
  EXPECT_NEAR(m.centring_p95, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.skeleton_length, 10.0);
  EXPECT_DOUBLE_EQ(m.truth_length, 10.0);
  EXPECT_EQ(m.components, 1);
  EXPECT_EQ(m.loops, 0);
  EXPECT_EQ(m.junctions, 0);
  EXPECT_EQ(m.ends, 2);
  EXPECT_EQ(m.truth_components, 1);
  EXPECT_EQ(m.truth_loops, 0);
  EXPECT_EQ(m.truth_ends, 2);
  std::string why = "stale";
  EXPECT_TRUE(passes(m, &why));
  EXPECT_EQ(why, "");
}

TEST(SkeletonMetrics, ShiftedInsideTheTube)
{
  const SkeletonMetrics m = evaluate(segment(0, 10, 0.5), straightTruth(), MetricsOptions());
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  EXPECT_NEAR(m.centring_median, 0.5, 1e-7);
  EXPECT_NEAR(m.centring_p95, 0.5, 1e-7);
}

TEST(SkeletonMetrics, ShiftedOutOfTheTube)
{
  const SkeletonMetrics m = evaluate(segment(0, 10, 2.0), straightTruth(), MetricsOptions());
  EXPECT_DOUBLE_EQ(m.coverage, 0.0);
  EXPECT_DOUBLE_EQ(m.precision, 0.0);
  EXPECT_NEAR(m.centring_median, 2.0, 1e-7);
  std::string why;
  EXPECT_FALSE(passes(m, &why));
  EXPECT_NE(why.find("coverage"), std::string::npos) << why;
  EXPECT_NE(why.find("precision"), std::string::npos) << why;

  // A tolerance of 2.5 radii takes it back in.
  MetricsOptions wide;
  wide.tolerance_factor = 2.5;
  const SkeletonMetrics w = evaluate(segment(0, 10, 2.0), straightTruth(), wide);
  EXPECT_DOUBLE_EQ(w.coverage, 1.0);
  EXPECT_DOUBLE_EQ(w.precision, 1.0);
  EXPECT_NEAR(w.centring_median, 2.0, 1e-7); // centring does not depend on the tolerance
}

TEST(SkeletonMetrics, FirstHalfOnly)
{
  // The skeleton covers [0, 5]; truth points up to x = 6 are within the radius 1 of its end,
  // so the covered length is 6 of 10.
  const SkeletonMetrics m = evaluate(segment(0, 5, 0), straightTruth(), MetricsOptions());
  EXPECT_NEAR(m.coverage, 0.6, kSpacing / 10.0);
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.skeleton_length, 5.0);
  std::string why;
  EXPECT_FALSE(passes(m, &why));
  EXPECT_NE(why.find("coverage"), std::string::npos) << why;
  EXPECT_EQ(why.find("precision"), std::string::npos) << why;
}

TEST(SkeletonMetrics, ExtendedBeyondTheEnd)
{
  // [0, 15] against [0, 10]: skeleton points up to x = 11 are within the radius 1 of the
  // truth's end, so 11 of 15 are within tolerance.
  const SkeletonMetrics m = evaluate(segment(0, 15, 0), straightTruth(), MetricsOptions());
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
  EXPECT_NEAR(m.precision, 11.0 / 15.0, kSpacing / 15.0);
  EXPECT_NEAR(m.centring_median, 0.0, 1e-12);
  // Beyond x = 10 the distance is x - 10, so the 95th percentile of the length is at
  // x - 10 = 0.95 * 15 - 10 = 4.25.
  EXPECT_NEAR(m.centring_p95, 4.25, kSpacing);
  std::string why;
  EXPECT_FALSE(passes(m, &why));
  EXPECT_NE(why.find("precision"), std::string::npos) << why;
}

TEST(SkeletonMetrics, RadiusInterpolatedAlongTruthEdges)
{
  // Radius 1 at x = 0 to 3 at x = 10, skeleton 2 away: within tolerance where 1 + 0.2 x >= 2,
  // that is x >= 5, for the truth and for the skeleton alike.
  const CurveSkeleton truth = graph({{0, 0, 0}, {10, 0, 0}}, {{0, 1}}, {1.0f, 3.0f});
  const SkeletonMetrics m = evaluate(segment(0, 10, 2.0), truth, MetricsOptions());
  const double spacing = 0.25 * 3.0; // at most the ratio times the largest radius
  EXPECT_NEAR(m.coverage, 0.5, spacing / 10.0);
  EXPECT_NEAR(m.precision, 0.5, spacing / 10.0);
  // 2 / (1 + 0.2 x) decreases along x, so its median is at x = 5.
  EXPECT_NEAR(m.centring_median, 1.0, 2.0 / (1.0 + 0.2 * (5.0 - spacing)) - 1.0);
}

TEST(SkeletonMetrics, ThinTubeInsideAThickOneTakesTheThickRadius)
{
  // A trunk of radius 1 along z, and a branch of radius 0.2 along x from the trunk's axis at
  // z = 5. The skeleton follows the trunk, and joins the branch's axis only where the
  // branch leaves the trunk (x = 1), by a diagonal from (0, 0, 5.9): inside the trunk, the
  // branch's axis is not the shape's medial axis.
  const CurveSkeleton thin_branch = graph({{0, 0, 5}, {5, 0, 5}}, {{0, 1}}, {0.2f, 0.2f});
  const CurveSkeleton truth = graph({{0, 0, 0}, {0, 0, 10}, {0, 0, 5}, {5, 0, 5}},
                                    {{0, 1}, {2, 3}}, {1.0f, 1.0f, 0.2f, 0.2f});
  const CurveSkeleton skeleton =
      graph({{0, 0, 0}, {0, 0, 5.9}, {0, 0, 10}, {1, 0, 5}, {5, 0, 5}},
            {{0, 1}, {1, 2}, {1, 3}, {3, 4}});
  // Branch points (x, 0, 5) with x <= 1 lie in the trunk, x from the trunk's axis: within
  // the trunk's radius. Every skeleton point lies in the trunk or on the branch's axis.
  const SkeletonMetrics m = evaluate(skeleton, truth, MetricsOptions());
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  // Against the branch alone its radius is 0.2 everywhere: (0.5, 0, 5) is 0.5 from the
  // skeleton's trunk and 0.9 * 0.5 / sqrt(1.81) = 0.33 from the diagonal, so uncovered;
  // uncovered for x from 0.2 to 1 - 0.2 sqrt(1.81) / 0.9 = 0.70.
  const SkeletonMetrics alone = evaluate(skeleton, thin_branch, MetricsOptions());
  EXPECT_NEAR(alone.coverage, 1.0 - (0.70 - 0.2) / 5.0, 2.0 * 0.05 / 5.0);
}

TEST(SkeletonMetrics, SquareMissingOneEdge)
{
  const CurveSkeleton truth = square({{0, 1}, {1, 2}, {2, 3}, {3, 0}}, {1, 1, 1, 1});
  const SkeletonMetrics m = evaluate(square({{0, 1}, {1, 2}, {2, 3}}), truth, MetricsOptions());
  EXPECT_EQ(m.truth_loops, 1);
  EXPECT_EQ(m.loops, 0);
  EXPECT_EQ(m.components, 1);
  EXPECT_EQ(m.truth_components, 1);
  EXPECT_EQ(m.ends, 2);
  EXPECT_EQ(m.truth_ends, 0);
  EXPECT_EQ(m.junctions, 0);
  EXPECT_EQ(m.truth_junctions, 0);
  // The missing side is covered only within 1 of its two ends: (30 + 2) / 40.
  EXPECT_NEAR(m.coverage, 0.8, 2.0 * kSpacing / 40.0);
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  std::string why;
  EXPECT_FALSE(passes(m, &why));
  EXPECT_NE(why.find("0 loops, the truth 1"), std::string::npos) << why;

  // The whole square passes.
  const SkeletonMetrics full = evaluate(square({{0, 1}, {1, 2}, {2, 3}, {3, 0}}), truth, {});
  EXPECT_EQ(full.loops, 1);
  EXPECT_TRUE(passes(full, &why)) << why;
}

namespace
{
/** Two or three junction nodes along x at the given positions, each with side branches, so
 *  every one has degree 3. */
CurveSkeleton
junctionChain(const std::vector<double>& xs, float radius)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::pair<int, int>> edges;
  const int n = static_cast<int>(xs.size());
  for (const double x : xs)
    points.push_back({x, 0, 0});
  for (int i = 0; i + 1 < n; ++i)
    edges.emplace_back(i, i + 1);
  // The first and last get two branches each, the middle ones one.
  const auto branch = [&](int from, double x, double y) {
    points.push_back({x, y, 0});
    edges.emplace_back(from, static_cast<int>(points.size()) - 1);
  };
  branch(0, xs.front() - 5, 3);
  branch(0, xs.front() - 5, -3);
  for (int i = 1; i + 1 < n; ++i)
    branch(i, xs[static_cast<std::size_t>(i)], 5);
  branch(n - 1, xs.back() + 5, 3);
  branch(n - 1, xs.back() + 5, -3);
  return graph(points, edges, std::vector<float>(points.size(), radius));
}
} // namespace

TEST(SkeletonMetrics, CloseJunctionsMerge)
{
  // 0.1 apart on a radius of 1: one junction, in the skeleton and in the truth.
  const CurveSkeleton close = junctionChain({0.0, 0.1}, 1.0f);
  const SkeletonMetrics m = evaluate(close, close, MetricsOptions());
  EXPECT_EQ(m.junctions, 1);
  EXPECT_EQ(m.truth_junctions, 1);
  EXPECT_EQ(m.ends, 4);

  // 3 apart: two.
  const CurveSkeleton far = junctionChain({0.0, 3.0}, 1.0f);
  const SkeletonMetrics f = evaluate(far, far, MetricsOptions());
  EXPECT_EQ(f.junctions, 2);
  EXPECT_EQ(f.truth_junctions, 2);

  // A chain 0.6 apart: the ends are 1.2 apart, yet all three are one group.
  const CurveSkeleton chain = junctionChain({0.0, 0.6, 1.2}, 1.0f);
  const SkeletonMetrics c = evaluate(chain, chain, MetricsOptions());
  EXPECT_EQ(c.junctions, 1);
  EXPECT_EQ(c.truth_junctions, 1);

  // The radius that decides is the truth's: against a thin truth, 0.1 is far.
  const CurveSkeleton thin = junctionChain({0.0, 0.1}, 0.05f);
  const SkeletonMetrics t = evaluate(close, thin, MetricsOptions());
  EXPECT_EQ(t.junctions, 2);
  EXPECT_EQ(t.truth_junctions, 2);
}

TEST(SkeletonMetrics, DisconnectedSkeleton)
{
  // Two pieces of the line and an isolated node.
  const CurveSkeleton skeleton =
      graph({{0, 0, 0}, {4, 0, 0}, {6, 0, 0}, {10, 0, 0}, {5, 0, 0}}, {{0, 1}, {2, 3}});
  const SkeletonMetrics m = evaluate(skeleton, straightTruth(), MetricsOptions());
  EXPECT_EQ(m.components, 3);
  EXPECT_EQ(m.loops, 0);
  EXPECT_EQ(m.ends, 4);
  EXPECT_DOUBLE_EQ(m.skeleton_length, 8.0);
  EXPECT_DOUBLE_EQ(m.coverage, 1.0); // the gap of 2 is within 1 of both pieces
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  std::string why;
  EXPECT_FALSE(passes(m, &why));
  EXPECT_NE(why.find("3 components, the truth 1"), std::string::npos) << why;
}

TEST(SkeletonMetrics, EmptySkeleton)
{
  const SkeletonMetrics m = evaluate(CurveSkeleton(), straightTruth(), MetricsOptions());
  EXPECT_EQ(m.coverage, 0.0);
  EXPECT_EQ(m.precision, 0.0);
  EXPECT_EQ(m.components, 0);
  EXPECT_EQ(m.loops, 0);
  EXPECT_EQ(m.junctions, 0);
  EXPECT_EQ(m.ends, 0);
  EXPECT_EQ(m.skeleton_length, 0.0);
  EXPECT_TRUE(std::isnan(m.centring_median));
  EXPECT_TRUE(std::isnan(m.centring_p95));
  EXPECT_EQ(m.truth_components, 1);
  EXPECT_DOUBLE_EQ(m.truth_length, 10.0);
  EXPECT_FALSE(passes(m, nullptr));
}

TEST(SkeletonMetrics, MalformedInputDoesNotCount)
{
  // Edges to missing nodes, to the node itself, of three indices, and a duplicate in the
  // other direction: only 0-1 is an edge.
  CurveSkeleton skeleton = segment(0, 10, 0);
  pcl::Vertices bad;
  for (const auto& indices : std::vector<pcl::Indices>{{0, 7}, {1, 1}, {0, 1, 0}, {1, 0}, {-1, 0}}) {
    bad.vertices = indices;
    skeleton.edges.push_back(bad);
  }
  // A node at NaN keeps its place in the graph but has no geometry.
  skeleton.nodes.push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  pcl::Vertices to_nan;
  to_nan.vertices = {1, 2};
  skeleton.edges.push_back(to_nan);
  const SkeletonMetrics m = evaluate(skeleton, straightTruth(), MetricsOptions());
  EXPECT_EQ(m.components, 1);
  EXPECT_EQ(m.loops, 0);
  EXPECT_DOUBLE_EQ(m.skeleton_length, 10.0);
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
  EXPECT_DOUBLE_EQ(m.precision, 1.0);

  // A truth without radii has tolerance 0: a shifted skeleton is nowhere within it.
  CurveSkeleton no_radii = straightTruth();
  no_radii.node_radius.clear();
  const SkeletonMetrics z = evaluate(segment(0, 10, 0.5), no_radii, MetricsOptions());
  EXPECT_EQ(z.coverage, 0.0);
  EXPECT_EQ(z.precision, 0.0);
  EXPECT_TRUE(std::isinf(z.centring_median));
}

TEST(SkeletonMetrics, InvalidOptions)
{
  std::string why;
  EXPECT_TRUE(validOptions(MetricsOptions(), &why));
  EXPECT_EQ(why, "");
  MetricsOptions bad;
  bad.tolerance_factor = -1.0;
  EXPECT_FALSE(validOptions(bad, &why));
  EXPECT_NE(why.find("tolerance_factor"), std::string::npos) << why;
  bad = MetricsOptions();
  bad.sample_spacing_ratio = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(validOptions(bad, &why));
  EXPECT_NE(why.find("sample_spacing_ratio"), std::string::npos) << why;

  // The graph counts are still measured; the scores are NaN, which never passes.
  const SkeletonMetrics m = evaluate(segment(0, 10, 0), straightTruth(), bad);
  EXPECT_TRUE(std::isnan(m.coverage));
  EXPECT_TRUE(std::isnan(m.precision));
  EXPECT_EQ(m.components, 1);
  EXPECT_DOUBLE_EQ(m.skeleton_length, 10.0);
  EXPECT_FALSE(passes(m, nullptr));
}

namespace
{
double
uniform(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * 0x1.0p-52 - 1.0;
}

using Vec = Eigen::Vector3d;

Vec
node(const CurveSkeleton& g, int i)
{
  return Vec(g.nodes[static_cast<std::size_t>(i)].x,
             g.nodes[static_cast<std::size_t>(i)].y,
             g.nodes[static_cast<std::size_t>(i)].z);
}

/** Distance and parameter by the clamped projection, over every segment. */
std::pair<double, double>
closest(const CurveSkeleton& g, const Vec& p, int& best_edge)
{
  double best = std::numeric_limits<double>::infinity(), best_t = 0.0;
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Vec a = node(g, g.edges[e].vertices[0]), b = node(g, g.edges[e].vertices[1]);
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    const double d = (a + t * (b - a) - p).norm();
    if (d < best) {
      best = d;
      best_t = t;
      best_edge = static_cast<int>(e);
    }
  }
  return {best, best_t};
}

double
truthRadius(const CurveSkeleton& truth, int edge, double t)
{
  const auto& v = truth.edges[static_cast<std::size_t>(edge)].vertices;
  return (1.0 - t) * truth.node_radius[static_cast<std::size_t>(v[0])] +
         t * truth.node_radius[static_cast<std::size_t>(v[1])];
}

/** The local radius at p, by scanning every truth edge: the radius at the closest point
 *  of edge `nearest` (parameter t), or the largest radius of the tubes, scaled by scale,
 *  that contain p. */
double
localRadius(const CurveSkeleton& truth, const Vec& p, int nearest, double t, double scale)
{
  double radius = truthRadius(truth, nearest, t);
  for (std::size_t e = 0; e < truth.edges.size(); ++e) {
    const Vec a = node(truth, truth.edges[e].vertices[0]);
    const Vec b = node(truth, truth.edges[e].vertices[1]);
    const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    const double r = truthRadius(truth, static_cast<int>(e), u);
    if ((a + u * (b - a) - p).norm() <= scale * r)
      radius = std::max(radius, r);
  }
  return radius;
}

/** Midpoint samples of pieces at most spacing long: (point, weight, edge, t). */
struct Sample
{
  Vec p;
  double weight;
  int edge;
  double t;
};

std::vector<Sample>
samples(const CurveSkeleton& g, double spacing)
{
  std::vector<Sample> out;
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Vec a = node(g, g.edges[e].vertices[0]), b = node(g, g.edges[e].vertices[1]);
    const double length = (b - a).norm();
    const int n = static_cast<int>(std::ceil(length / spacing));
    for (int k = 0; k < n; ++k) {
      const double t = (k + 0.5) / n;
      out.push_back({a + t * (b - a), length / n, static_cast<int>(e), t});
    }
  }
  return out;
}

double
quantile(std::vector<std::pair<double, double>> v, double q)
{
  std::sort(v.begin(), v.end());
  double total = 0.0, cumulative = 0.0;
  for (const auto& x : v)
    total += x.second;
  for (const auto& x : v) {
    cumulative += x.second;
    if (cumulative >= q * total)
      return x.first;
  }
  return v.back().first;
}
} // namespace

// Random polylines (an odd number of truth nodes, so the median radius is one of them) and
// a noisy copy with a spur: the scores equal a brute-force scan with the same sampling.
TEST(SkeletonMetrics, MatchesBruteForceOnRandomGraphs)
{
  std::mt19937_64 rng(2024);
  for (int trial = 0; trial < 5; ++trial) {
    CurveSkeleton truth, skeleton;
    Vec p(0, 0, 0);
    const int num_nodes = 41;
    for (int i = 0; i < num_nodes; ++i) {
      truth.nodes.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                          static_cast<float>(p.z())));
      truth.node_radius.push_back(static_cast<float>(1.0 + 0.5 * uniform(rng)));
      const Vec q = p + 0.6 * Vec(uniform(rng), uniform(rng), uniform(rng));
      skeleton.nodes.push_back(pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                             static_cast<float>(q.z())));
      if (i > 0) {
        pcl::Vertices e;
        e.vertices = {i - 1, i};
        truth.edges.push_back(e);
        skeleton.edges.push_back(e);
      }
      p += 2.0 * Vec(1.0, uniform(rng), uniform(rng));
    }
    // A spur out of the tube from node 20, which makes it a junction.
    pcl::PointXYZ tip = skeleton.nodes[20];
    tip.y += 5.0f;
    skeleton.nodes.push_back(tip);
    pcl::Vertices spur;
    spur.vertices = {20, num_nodes};
    skeleton.edges.push_back(spur);

    MetricsOptions options;
    options.tolerance_factor = 0.5 + 0.3 * trial;
    const SkeletonMetrics m = evaluate(skeleton, truth, options);

    std::vector<float> radii = truth.node_radius;
    std::nth_element(radii.begin(), radii.begin() + num_nodes / 2, radii.end());
    const double spacing = options.sample_spacing_ratio * radii[num_nodes / 2];

    double covered = 0.0, truth_length = 0.0;
    for (const Sample& s : samples(truth, spacing)) {
      int edge = -1;
      const double tolerance =
          options.tolerance_factor *
          localRadius(truth, s.p, s.edge, s.t, options.tolerance_factor);
      truth_length += s.weight;
      if (closest(skeleton, s.p, edge).first <= tolerance)
        covered += s.weight;
    }
    double precise = 0.0, skeleton_length = 0.0;
    std::vector<std::pair<double, double>> centring;
    for (const Sample& s : samples(skeleton, spacing)) {
      int edge = -1;
      const auto [distance, t] = closest(truth, s.p, edge);
      const double radius = localRadius(truth, s.p, edge, t, 1.0);
      const double tolerance_radius =
          localRadius(truth, s.p, edge, t, options.tolerance_factor);
      skeleton_length += s.weight;
      if (distance <= options.tolerance_factor * tolerance_radius)
        precise += s.weight;
      centring.emplace_back(distance / radius, s.weight);
    }
    EXPECT_NEAR(m.coverage, covered / truth_length, 1e-9) << "trial " << trial;
    EXPECT_NEAR(m.precision, precise / skeleton_length, 1e-9) << "trial " << trial;
    EXPECT_NEAR(m.centring_median, quantile(centring, 0.5), 1e-9) << "trial " << trial;
    EXPECT_NEAR(m.centring_p95, quantile(centring, 0.95), 1e-9) << "trial " << trial;
    EXPECT_NEAR(m.truth_length, truth_length, 1e-9);
    EXPECT_NEAR(m.skeleton_length, skeleton_length, 1e-9);
    // Scores strictly between 0 and 1, or the comparison would prove little.
    EXPECT_GT(m.precision, 0.0);
    EXPECT_LT(m.precision, 1.0);
    EXPECT_EQ(m.components, 1);
    EXPECT_EQ(m.loops, 0);
    EXPECT_EQ(m.junctions, 1);
    EXPECT_EQ(m.ends, 3);
  }
}
