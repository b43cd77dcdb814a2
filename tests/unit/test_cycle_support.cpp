/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * chainAxisSupport and cutUnsupportedCycleChains on graphs laid by hand inside scanned
 * tubes with exact axes: two rails side by side, joined into a rectangle, whose gap a
 * chain without a tube crosses (the contraction's false loop on a thinly scanned helix) or
 * a scanned rung crosses (a true hole); two rails joined by the crossing alone, which is
 * kept, since cutting it would split the skeleton; and a ring whose windows mostly show no
 * axis, which a few crosswise ones do not cut.
 */
#include <pcl_l1skeleton/graph/cycle_support.h>
#include <pcl_l1skeleton/graph/inside_test.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using pcl::l1skeleton::chainAxisSupport;
using pcl::l1skeleton::ChainAxisSupport;
using pcl::l1skeleton::connectedComponents;
using pcl::l1skeleton::cutUnsupportedCycleChains;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::independentLoops;
using pcl::l1skeleton::InsideTest;
using pcl::l1skeleton::Points;

constexpr double kTube = 0.1;
constexpr double kPointsPerUnit = 1300.0; // along a tube's axis
// The rails: along x from 0 to kLength, at z = 0 and z = kGap (their surfaces 0.6 apart).
constexpr double kLength = 3.0;
constexpr double kGap = 0.8;
constexpr double kSpacing = 0.05; // between the nodes of a rail's axis
constexpr double kCrossingX = 1.5;

void
addTube(Points& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b, unit::Random& rng)
{
  unit::addTubeSurface(q, a, b, kTube, static_cast<int>((b - a).norm() * kPointsPerUnit), rng);
}

// The nodes of the segment a-b, kSpacing apart, a included and b not; returns the first.
int
addNodes(Graph& g, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const int first = static_cast<int>(g.nodes.size());
  const int steps = static_cast<int>(std::lround((b - a).norm() / kSpacing));
  for (int i = 0; i < steps; ++i)
    g.nodes.push_back(a + (b - a) * (static_cast<double>(i) / steps));
  return first;
}

// The node of g at x (laid exactly there).
int
nodeAt(const Graph& g, const Eigen::Vector3d& x)
{
  for (std::size_t v = 0; v < g.nodes.size(); ++v)
    if ((g.nodes[v] - x).norm() < 1e-9)
      return static_cast<int>(v);
  return -1;
}

// A straight chain of `count` nodes from node a to node b of g (its ends are a and b).
std::vector<int>
layCrossing(Graph& g, int a, int b, int count)
{
  std::vector<int> chain{a};
  const Eigen::Vector3d pa = g.nodes[static_cast<std::size_t>(a)], pb = g.nodes[static_cast<std::size_t>(b)];
  for (int i = 1; i + 1 < count; ++i) {
    chain.push_back(static_cast<int>(g.nodes.size()));
    g.nodes.push_back(pa + (pb - pa) * (static_cast<double>(i) / (count - 1)));
  }
  chain.push_back(b);
  for (std::size_t i = 1; i < chain.size(); ++i)
    g.edges.push_back({chain[i - 1], chain[i]});
  return chain;
}

std::vector<double>
localRadii(const Graph& g, const InsideTest& inside)
{
  std::vector<double> r;
  for (const Eigen::Vector3d& x : g.nodes)
    r.push_back(inside.localRadius(x));
  return r;
}

// The rails, scanned, their ends joined by scanned rungs: one ring of nodes round the
// rectangle. With rungs false, the rails alone: two open chains.
void
layRails(Points& q, Graph& g, bool rungs, unit::Random& rng)
{
  const Eigen::Vector3d c[4] = {{0, 0, 0}, {kLength, 0, 0}, {kLength, 0, kGap}, {0, 0, kGap}};
  for (int k = 0; k < 4; ++k) {
    if (!rungs && k % 2 == 1)
      continue;
    addTube(q, c[k], c[(k + 1) % 4], rng);
    // With rungs every side runs on into the next; without, each rail ends at its end.
    const int first = addNodes(g, c[k], c[(k + 1) % 4]);
    if (!rungs)
      g.nodes.push_back(c[(k + 1) % 4]);
    for (int v = rungs ? std::max(first, 1) : first + 1; v < static_cast<int>(g.nodes.size()); ++v)
      g.edges.push_back({v - 1, v});
  }
  if (rungs)
    g.edges.push_back({static_cast<int>(g.nodes.size()) - 1, 0});
}

TEST(ChainAxisSupport, TheDataRunAlongARailAndAcrossTheGapBetweenRails)
{
  unit::Random rng(11);
  Points q;
  Graph g;
  layRails(q, g, true, rng);
  const int lower = nodeAt(g, {kCrossingX, 0, 0}), upper = nodeAt(g, {kCrossingX, 0, kGap});
  ASSERT_GE(lower, 0);
  ASSERT_GE(upper, 0);
  const std::vector<int> crossing = layCrossing(g, lower, upper, 6);
  const unit::BruteForceSearch search(q);
  const std::vector<double> radius = localRadii(g, InsideTest(search));

  std::vector<int> rail; // the lower rail from x = 0.5 to x = 2.5
  for (int v = nodeAt(g, {0.5, 0, 0}); v <= nodeAt(g, {2.5, 0, 0}); ++v)
    rail.push_back(v);
  const ChainAxisSupport along = chainAxisSupport(g, rail, radius, q, search);
  EXPECT_GT(along.judged, 30); // of the 38 probes
  EXPECT_GT(along.median_cosine, 0.95);

  const ChainAxisSupport across = chainAxisSupport(g, crossing, radius, q, search);
  EXPECT_GE(across.judged, 2);
  EXPECT_LT(across.median_cosine, 0.1); // the rails are perpendicular to it
}

TEST(ChainAxisSupport, ABarelyScannedStretchIsNotJudged)
{
  // A chain along x runs through a dense ball of points, which has no axis, and then
  // through a stretch that holds only three short lines of points across it (what a scan
  // may leave where it barely saw a tube: outliers, the rim of the seen side). Their axis
  // crosses the chain, but their windows hold a fraction of the chain's usual count.
  unit::Random rng(15);
  Points q;
  for (int i = 0; i < 4000; ++i) {
    Eigen::Vector3d p;
    do
      p = rng.inBox(-0.5, 0.5);
    while (p.norm() > 0.5);
    q.push_back(p + Eigen::Vector3d(0.75, 0.0, 0.0));
  }
  for (const double x : {1.45, 1.65, 1.85})
    for (int i = 0; i < 40; ++i)
      q.push_back({x, -0.3 + 0.6 * i / 39.0, 0.0});
  Graph g;
  std::vector<int> chain;
  for (int i = 0; i <= 40; ++i) {
    chain.push_back(static_cast<int>(g.nodes.size()));
    g.nodes.push_back({0.05 * i, 0.0, 0.0});
  }
  const std::vector<double> radius(g.nodes.size(), 0.05); // windows of 0.2
  const unit::BruteForceSearch search(q);
  const ChainAxisSupport support = chainAxisSupport(g, chain, radius, q, search);
  // Judged, the lines would give cosines near 0 (6 probes against the ball's 1 or 2).
  EXPECT_GT(support.median_cosine, 0.9);
}

TEST(CutUnsupportedCycleChains, CutsTheCrossingThatClosesAFalseLoop)
{
  unit::Random rng(12);
  Points q;
  Graph g;
  layRails(q, g, true, rng);
  const std::size_t ring_edges = g.edges.size();
  const std::vector<int> crossing =
      layCrossing(g, nodeAt(g, {kCrossingX, 0, 0}), nodeAt(g, {kCrossingX, 0, kGap}), 6);
  const unit::BruteForceSearch search(q);
  ASSERT_EQ(independentLoops(g), 2);

  EXPECT_EQ(cutUnsupportedCycleChains(g, localRadii(g, InsideTest(search)), q, search), 1);
  EXPECT_EQ(independentLoops(g), 1); // the rectangle's hole
  // The ring is whole, and the crossing gone.
  EXPECT_EQ(g.edges.size(), ring_edges);
  for (std::size_t i = 1; i < crossing.size(); ++i)
    EXPECT_FALSE(unit::hasEdge(g, crossing[i - 1], crossing[i]));
}

TEST(CutUnsupportedCycleChains, KeepsAScannedRung)
{
  // The same crossing with a tube round it: a rung of a ladder, a true hole on either side.
  unit::Random rng(13);
  Points q;
  Graph g;
  layRails(q, g, true, rng);
  addTube(q, {kCrossingX, 0, 0}, {kCrossingX, 0, kGap}, rng);
  layCrossing(g, nodeAt(g, {kCrossingX, 0, 0}), nodeAt(g, {kCrossingX, 0, kGap}), 6);
  const unit::BruteForceSearch search(q);
  const std::size_t edges = g.edges.size();

  EXPECT_EQ(cutUnsupportedCycleChains(g, localRadii(g, InsideTest(search)), q, search), 0);
  EXPECT_EQ(g.edges.size(), edges);
  EXPECT_EQ(independentLoops(g), 2);
}

TEST(CutUnsupportedCycleChains, KeepsACrossingThatIsTheOnlyLink)
{
  unit::Random rng(14);
  Points q;
  Graph g;
  layRails(q, g, false, rng);
  layCrossing(g, nodeAt(g, {kCrossingX, 0, 0}), nodeAt(g, {kCrossingX, 0, kGap}), 6);
  const unit::BruteForceSearch search(q);
  std::vector<int> component;
  ASSERT_EQ(connectedComponents(g, component), 1);
  const std::size_t edges = g.edges.size();

  EXPECT_EQ(cutUnsupportedCycleChains(g, localRadii(g, InsideTest(search)), q, search), 0);
  EXPECT_EQ(g.edges.size(), edges);
  EXPECT_EQ(connectedComponents(g, component), 1);
}

TEST(CutUnsupportedCycleChains, AFewClearWindowsDoNotCutARingWhoseOthersShowNoAxis)
{
  // A square ring of nodes with a spur at its first node (so the ring is a chain from that
  // node back to it), inside a uniform block of points: windows of 0.2 there have no clear
  // axis, as the patches of a tube scanned from one side around a misjudged radius. Lines
  // of points across the ring make some windows clear, with an axis across the chain.
  const auto layRing = [](Graph& g) {
    const Eigen::Vector3d c[4] = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}};
    for (int k = 0; k < 4; ++k)
      addNodes(g, c[k], c[(k + 1) % 4]);
    const int n = static_cast<int>(g.nodes.size());
    for (int v = 0; v < n; ++v)
      g.edges.push_back({v, (v + 1) % n});
    g.nodes.push_back({-0.05, 0, -0.05});
    g.nodes.push_back({-0.1, 0, -0.1});
    g.edges.push_back({0, n});
    g.edges.push_back({n, n + 1});
  };
  const auto block = [](unit::Random& rng) {
    Points q;
    for (int i = 0; i < 3000; ++i) {
      const Eigen::Vector3d u = rng.inBox(0.0, 1.0);
      q.push_back({-0.3 + 1.6 * u.x(), -0.3 + 0.6 * u.y(), -0.3 + 1.6 * u.z()});
    }
    return q;
  };
  // Lines along y (across the ring, in the xz-plane) through the given points of it.
  const auto addLines = [](Points& q, const std::vector<Eigen::Vector3d>& at) {
    for (const Eigen::Vector3d& c : at)
      for (int i = 0; i < 1000; ++i)
        q.push_back(c + Eigen::Vector3d(0.0, -0.3 + 0.6 * i / 999.0, 0.0));
  };
  const std::vector<int> ring = [&] {
    Graph g;
    layRing(g);
    std::vector<int> r;
    for (int v = 0; v < 80; ++v)
      r.push_back(v);
    r.push_back(0);
    return r;
  }();
  const std::vector<double> radius(82, 0.05);

  unit::Random rng(16);
  Graph few;
  layRing(few);
  Points q = block(rng);
  addLines(q, {{0.3, 0, 0}, {0.7, 0, 0}});
  {
    const unit::BruteForceSearch search(q);
    const ChainAxisSupport s = chainAxisSupport(few, ring, radius, q, search);
    // Enough judged, all across, but under a quarter of the probes: kept.
    ASSERT_GE(s.judged, 2);
    EXPECT_LT(s.judged, s.probes / 4);
    EXPECT_LT(s.median_cosine, 0.6);
    EXPECT_EQ(cutUnsupportedCycleChains(few, radius, q, search), 0);
    EXPECT_EQ(independentLoops(few), 1);
  }
  // Lines all round the ring, 0.25 apart (each alone in the windows near it): over a quarter
  // of the probes judged, and the ring is cut.
  Graph many;
  layRing(many);
  std::vector<Eigen::Vector3d> at;
  for (const double t : {0.125, 0.375, 0.625, 0.875})
    for (const Eigen::Vector3d& side : {Eigen::Vector3d(t, 0, 0), Eigen::Vector3d(1, 0, t),
                                        Eigen::Vector3d(t, 0, 1), Eigen::Vector3d(0, 0, t)})
      at.push_back(side);
  addLines(q, at);
  const unit::BruteForceSearch search(q);
  const ChainAxisSupport s = chainAxisSupport(many, ring, radius, q, search);
  EXPECT_GE(s.judged, s.probes / 4);
  EXPECT_LT(s.median_cosine, 0.6);
  EXPECT_EQ(cutUnsupportedCycleChains(many, radius, q, search), 1);
  EXPECT_EQ(independentLoops(many), 0);
}

} // namespace
