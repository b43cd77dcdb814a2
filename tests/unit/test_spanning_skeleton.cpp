/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * spanningSkeleton's holes on graphs laid by hand, with the inside test given as a plain
 * predicate: a hole edge is closed when its cycle is long and it stays inside the shape,
 * or when it continues a free end across a gap in the data; a contact between the sides
 * of two branches across empty space is not closed.
 */
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/spanning_skeleton.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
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

// An arch: a left leg from (0,0) up to (0,2), a top to (1,2) and a right leg down to (1,0),
// at 0.1 spacing (nodes 0..20, 21..29, 30..50). Two more candidates cross the air under it,
// both 1.0 long, between paths 3 long (a hole by length): one between the middles of the
// legs (nodes 10 and 40, each inside a branch), one between the feet (nodes 0 and 50, free
// ends pointing down, 90 degrees off the gap).
struct Arch
{
  Points nodes;
  std::vector<Edge> candidates;
  Arch()
  {
    for (int i = 0; i <= 20; ++i)
      nodes.emplace_back(0.0, 0.1 * i, 0.0);
    for (int i = 1; i <= 9; ++i)
      nodes.emplace_back(0.1 * i, 2.0, 0.0);
    for (int i = 20; i >= 0; --i)
      nodes.emplace_back(1.0, 0.1 * i, 0.0);
    chainEdges(candidates, 0, static_cast<int>(nodes.size()) - 1);
    candidates.push_back({10, 40});
    candidates.push_back({0, 50});
  }
};

TEST(SpanningSkeleton, NoHoleAcrossEmptySpace)
{
  const Arch arch;
  ASSERT_EQ(arch.nodes.size(), 51u);
  const std::vector<double> scale(arch.nodes.size(), kScale);
  const auto edges =
      spanningSkeleton(arch.nodes, arch.candidates, scale, kLoopFactor, kNeverInside);
  EXPECT_EQ(loopsOf(arch.nodes, edges), 0);
  EXPECT_EQ(edges.size(), arch.nodes.size() - 1);
}

TEST(SpanningSkeleton, HolesInsideTheShapeAreClosed)
{
  // The same candidates inside the shape: the middles close first (the earlier of two equal
  // lengths), then the feet, whose way round through the middles (3.0) is still a hole.
  const Arch arch;
  const std::vector<double> scale(arch.nodes.size(), kScale);
  const auto edges =
      spanningSkeleton(arch.nodes, arch.candidates, scale, kLoopFactor, kAlwaysInside);
  EXPECT_EQ(loopsOf(arch.nodes, edges), 2);
  // Without a predicate every hole edge is taken, as before the inside rule.
  const auto unchecked = spanningSkeleton(arch.nodes, arch.candidates, scale, kLoopFactor);
  EXPECT_EQ(unchecked, edges);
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

} // namespace
