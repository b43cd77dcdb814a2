/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * ForestPaths against brute force: on random forests (random trees over random points,
 * deep chains among them), the length of every pair's path equals that of a plain
 * breadth-first walk summed edge by edge, within the stated rounding bound, and pairs in
 * different trees have none.
 */
#include <pcl_l1skeleton/graph/forest_paths.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{
using pcl::l1skeleton::ForestPaths;
using pcl::l1skeleton::Points;

using Adjacency = std::vector<std::vector<int>>;

void
link(Adjacency& adj, int a, int b)
{
  adj[static_cast<std::size_t>(a)].push_back(b);
  adj[static_cast<std::size_t>(b)].push_back(a);
}

// Path lengths from a to every node by walking the forest from a (the unique path).
std::vector<double>
walkFrom(const Points& nodes, const Adjacency& adj, int a)
{
  std::vector<double> dist(nodes.size(), std::numeric_limits<double>::infinity());
  std::vector<int> stack{a};
  dist[static_cast<std::size_t>(a)] = 0.0;
  while (!stack.empty()) {
    const auto v = static_cast<std::size_t>(stack.back());
    stack.pop_back();
    for (const int w : adj[v]) {
      const auto wi = static_cast<std::size_t>(w);
      if (std::isinf(dist[wi])) {
        dist[wi] = dist[v] + (nodes[wi] - nodes[v]).norm();
        stack.push_back(w);
      }
    }
  }
  return dist;
}

void
expectAllPairsMatch(const Points& nodes, const Adjacency& adj)
{
  const ForestPaths paths(nodes, adj);
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    const auto want = walkFrom(nodes, adj, static_cast<int>(a));
    for (std::size_t b = 0; b < nodes.size(); ++b) {
      const double got = paths.length(static_cast<int>(a), static_cast<int>(b));
      if (std::isinf(want[b])) {
        EXPECT_TRUE(std::isinf(got)) << a << " " << b;
        continue;
      }
      const double bound = paths.errorBound(static_cast<int>(a), static_cast<int>(b));
      EXPECT_GE(bound, 0.0);
      EXPECT_LE(bound, 1e-9 * (1.0 + want[b]));
      EXPECT_NEAR(got, want[b], bound) << a << " " << b;
    }
  }
}

TEST(ForestPaths, RandomTreesMatchAWalk)
{
  unit::Random rng(11);
  for (int round = 0; round < 5; ++round) {
    SCOPED_TRACE(round);
    const Points nodes = unit::boxCloud(150, -1.0, 1.0, 20 + static_cast<std::uint64_t>(round));
    Adjacency adj(nodes.size());
    // Every node but the tree roots hangs from a random earlier node; some nodes (about
    // one in twenty) start a new tree, so the forest has several.
    for (std::size_t v = 1; v < nodes.size(); ++v)
      if (rng.uniform() > 0.05)
        link(adj, static_cast<int>(v), static_cast<int>(rng.index(v)));
    expectAllPairsMatch(nodes, adj);
  }
}

TEST(ForestPaths, DeepChainsAndLoneNodes)
{
  // A chain of 300 nodes (depth far beyond one lifting step), with its nodes numbered out
  // of order so that the root is in its middle, plus lone nodes and a two-node tree.
  Points nodes;
  for (int i = 0; i < 300; ++i)
    nodes.emplace_back(0.01 * i, 0.001 * (i % 7), 0.0);
  nodes.emplace_back(5.0, 5.0, 5.0);
  nodes.emplace_back(6.0, 5.0, 5.0);
  nodes.emplace_back(7.0, 5.0, 5.0);
  std::vector<int> chain;
  for (int i = 0; i < 300; ++i)
    chain.push_back((i * 7 + 150) % 300); // 7 and 300 are coprime: a permutation
  Adjacency adj(nodes.size());
  for (std::size_t k = 1; k < chain.size(); ++k)
    link(adj, chain[k - 1], chain[k]);
  link(adj, 301, 302);
  expectAllPairsMatch(nodes, adj);
  const ForestPaths paths(nodes, adj);
  EXPECT_EQ(paths.length(300, 300), 0.0);
  EXPECT_TRUE(std::isinf(paths.length(300, 301)));
}

} // namespace
