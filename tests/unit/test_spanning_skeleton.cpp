/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * spanningSkeleton's holes on graphs laid by hand, with the inside test given as a plain
 * predicate: a hole edge is closed when its cycle is long (against the nodes' scale and
 * against the edge) and it stays inside the shape, or when it continues a free end across
 * a gap in the data; a contact between the sides of two branches across empty space, and
 * a chord across a knot, are not closed. And on random graphs, the whole result against a
 * plain reference of the rule: Kruskal's forest, then each left-out candidate, shortest
 * first, searched with an unbounded Dijkstra.
 */
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/spanning_skeleton.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <vector>

namespace
{
using pcl::l1skeleton::Edge;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::independentLoops;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::spanningSkeleton;
using unit::kPi;

constexpr double kLoopFactor = 6.0;
constexpr double kScale = 0.1; // bound of a hole: 6 * 0.1 = 0.6

// Chain edges between consecutive nodes first..last.
void
chainEdges(std::vector<Edge>& edges, int first, int last)
{
  for (int i = first + 1; i <= last; ++i)
    edges.push_back({i - 1, i});
}

int
loopsOf(const Points& nodes, const std::vector<Edge>& edges)
{
  Graph g;
  g.nodes = nodes;
  g.edges = edges;
  return independentLoops(g);
}

// The rule of spanningSkeleton (without the inside test) in its plainest form.
double
shortestPath(const Points& nodes, const std::vector<std::vector<int>>& adj, int a, int b)
{
  std::vector<double> dist(nodes.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[static_cast<std::size_t>(a)] = 0.0;
  queue.emplace(0.0, a);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[static_cast<std::size_t>(v)])
      continue;
    for (const int w : adj[static_cast<std::size_t>(v)]) {
      const double nd = d + (nodes[static_cast<std::size_t>(v)] - nodes[static_cast<std::size_t>(w)]).norm();
      if (nd < dist[static_cast<std::size_t>(w)]) {
        dist[static_cast<std::size_t>(w)] = nd;
        queue.emplace(nd, w);
      }
    }
  }
  return dist[static_cast<std::size_t>(b)];
}

std::vector<Edge>
referenceSkeleton(const Points& nodes,
                  std::vector<Edge> candidates,
                  const std::vector<double>& scale,
                  double loop_factor)
{
  const auto length = [&](const Edge& e) {
    return (nodes[static_cast<std::size_t>(e[0])] - nodes[static_cast<std::size_t>(e[1])]).norm();
  };
  std::sort(candidates.begin(), candidates.end(),
            [&](const Edge& x, const Edge& y) { return length(x) < length(y); });
  std::vector<int> parent(nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<Edge> chosen, rest;
  for (const Edge& e : candidates) {
    const int ra = pcl::l1skeleton::unionFindRoot(parent, e[0]);
    const int rb = pcl::l1skeleton::unionFindRoot(parent, e[1]);
    if (ra == rb) {
      rest.push_back(e);
      continue;
    }
    parent[static_cast<std::size_t>(ra)] = rb;
    chosen.push_back(e);
  }
  std::vector<std::vector<int>> adj(nodes.size());
  for (const Edge& e : chosen) {
    adj[static_cast<std::size_t>(e[0])].push_back(e[1]);
    adj[static_cast<std::size_t>(e[1])].push_back(e[0]);
  }
  for (const Edge& e : rest) {
    const double bound =
        std::max(loop_factor * std::max(scale[static_cast<std::size_t>(e[0])],
                                        scale[static_cast<std::size_t>(e[1])]),
                 4.0 * length(e));
    if (shortestPath(nodes, adj, e[0], e[1]) <= bound)
      continue;
    chosen.push_back(e);
    adj[static_cast<std::size_t>(e[0])].push_back(e[1]);
    adj[static_cast<std::size_t>(e[1])].push_back(e[0]);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

const auto kNeverInside = [](int, int) { return false; };
const auto kAlwaysInside = [](int, int) { return true; };

// A ring of radius 1 traced from 0 to 340 degrees at 5-degree steps (69 nodes): its two
// free ends face each other across a gap of 20 degrees (0.347), the candidate that closes it.
struct OpenRing
{
  Points nodes;
  std::vector<Edge> candidates;
  OpenRing()
  {
    for (int d = 0; d <= 340; d += 5)
      nodes.emplace_back(std::cos(d * kPi / 180.0), std::sin(d * kPi / 180.0), 0.0);
    const int last = static_cast<int>(nodes.size()) - 1;
    chainEdges(candidates, 0, last);
    candidates.push_back({0, last});
  }
};

TEST(SpanningSkeleton, AGapInTheDataBetweenFreeEndsClosesTheRing)
{
  const OpenRing ring;
  const std::vector<double> scale(ring.nodes.size(), kScale);
  // The gap holds no data (never inside), but it continues both free ends.
  const auto edges =
      spanningSkeleton(ring.nodes, ring.candidates, scale, kLoopFactor, kNeverInside);
  EXPECT_EQ(edges.size(), ring.nodes.size());
  EXPECT_EQ(loopsOf(ring.nodes, edges), 1);
}

// An arch of legs `height` tall and a top 1 wide, nodes at 0.1 spacing: the left leg from
// (0,0) up to (0,height) (nodes 0..10 height), the top, and the right leg down to (1,0)
// (the last node). The chain is the forest; extra candidates cross the air under it.
struct Arch
{
  Points nodes;
  std::vector<Edge> candidates;
  int legNodes; // nodes per leg
  explicit Arch(int height)
  {
    legNodes = 10 * height + 1;
    for (int i = 0; i < legNodes; ++i)
      nodes.emplace_back(0.0, 0.1 * i, 0.0);
    for (int i = 1; i <= 9; ++i)
      nodes.emplace_back(0.1 * i, static_cast<double>(height), 0.0);
    for (int i = legNodes - 1; i >= 0; --i)
      nodes.emplace_back(1.0, 0.1 * i, 0.0);
    chainEdges(candidates, 0, static_cast<int>(nodes.size()) - 1);
  }
  int
  last() const
  {
    return static_cast<int>(nodes.size()) - 1;
  }
  // The right leg's node at the height of left node i.
  int
  across(int i) const
  {
    return last() - i;
  }
};

TEST(SpanningSkeleton, NoHoleAcrossEmptySpace)
{
  // Legs 2 tall. Two candidates 1.0 long cross the air: between the legs at height 0.3
  // (nodes inside a branch; the way round is 1.7 + 1 + 1.7 = 4.4) and between the feet
  // (free ends pointing down, 90 degrees off the gap; the way round is 5). Both ways round
  // are holes by length; neither edge stays inside the shape or continues a free end.
  Arch arch(2);
  ASSERT_EQ(arch.nodes.size(), 51u);
  arch.candidates.push_back({3, arch.across(3)});
  arch.candidates.push_back({0, arch.last()});
  const std::vector<double> scale(arch.nodes.size(), kScale);
  const auto edges =
      spanningSkeleton(arch.nodes, arch.candidates, scale, kLoopFactor, kNeverInside);
  EXPECT_EQ(loopsOf(arch.nodes, edges), 0);
  EXPECT_EQ(edges.size(), arch.nodes.size() - 1);
  // Inside the shape the first is a hole; after it the feet's way round through it is
  // 0.3 + 1 + 0.3 = 1.6, under 4 times their gap: the same hole again, not a second one.
  const auto inside =
      spanningSkeleton(arch.nodes, arch.candidates, scale, kLoopFactor, kAlwaysInside);
  EXPECT_EQ(loopsOf(arch.nodes, inside), 1);
  // Without a predicate every hole edge is taken, as before the inside rule.
  EXPECT_EQ(spanningSkeleton(arch.nodes, arch.candidates, scale, kLoopFactor), inside);
}

TEST(SpanningSkeleton, AChordAcrossAKnotIsNoHole)
{
  // Legs 1 tall: the chord between the feet (1.0) closes a way round of 3, long by the
  // scale rule (6 * 0.1) but under 4 times the chord: a knot, not a hole, even inside.
  Arch knot(1);
  knot.candidates.push_back({0, knot.last()});
  const std::vector<double> scale(knot.nodes.size(), kScale);
  EXPECT_EQ(loopsOf(knot.nodes, spanningSkeleton(knot.nodes, knot.candidates, scale, kLoopFactor,
                                                 kAlwaysInside)),
            0);
  // Legs 2 tall: the way round is 5, more than 4 chords: a hole.
  Arch cell(2);
  cell.candidates.push_back({0, cell.last()});
  const std::vector<double> cell_scale(cell.nodes.size(), kScale);
  EXPECT_EQ(loopsOf(cell.nodes, spanningSkeleton(cell.nodes, cell.candidates, cell_scale,
                                                 kLoopFactor, kAlwaysInside)),
            1);
}

TEST(SpanningSkeleton, AShortCycleIsNoHoleEvenInside)
{
  // A bound beyond the ring's circumference: the gap is a knot, not a hole.
  const OpenRing ring;
  const std::vector<double> scale(ring.nodes.size(), 2.0);
  const auto edges =
      spanningSkeleton(ring.nodes, ring.candidates, scale, kLoopFactor, kAlwaysInside);
  EXPECT_EQ(loopsOf(ring.nodes, edges), 0);
}

TEST(SpanningSkeleton, RandomGraphsMatchThePlainRule)
{
  // Noisy rings and figure-eights of nodes, far denser than their candidate radius (as on a
  // thin wire, where nearly every candidate has a short way round), with random scales:
  // some gaps are holes and some are not, and the result is the reference's edge for edge.
  unit::Random rng(5);
  int holes = 0;
  for (int round = 0; round < 10; ++round) {
    SCOPED_TRACE(round);
    Points nodes;
    const int count = 150 + 25 * round;
    const int lobes = 1 + round % 2;
    for (int i = 0; i < count; ++i) {
      const double t = 2.0 * kPi * (i + 0.3 * rng.uniform()) / count;
      const double x = lobes == 1 ? std::cos(t) : std::sin(t);
      const double y = lobes == 1 ? std::sin(t) : std::sin(t) * std::cos(t);
      nodes.emplace_back(x + 0.01 * rng.normal(), y + 0.01 * rng.normal(), 0.01 * rng.normal());
    }
    std::vector<double> scale(nodes.size());
    for (auto& sc : scale)
      sc = rng.uniform(0.02, 1.2);
    const double radius = rng.uniform(0.05, 0.25);
    std::vector<Edge> candidates;
    for (int a = 0; a < count; ++a)
      for (int b = a + 1; b < count; ++b)
        if ((nodes[static_cast<std::size_t>(a)] - nodes[static_cast<std::size_t>(b)]).norm() <= radius)
          candidates.push_back({a, b});
    const auto want = referenceSkeleton(nodes, candidates, scale, kLoopFactor);
    EXPECT_EQ(spanningSkeleton(nodes, candidates, scale, kLoopFactor), want);
    holes += loopsOf(nodes, want);
  }
  EXPECT_GT(holes, 3); // the rule closed holes as well as leaving chords out
}

} // namespace
