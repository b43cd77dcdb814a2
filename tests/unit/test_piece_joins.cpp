/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * PieceJoins against the components and adjacency of the graph it grows, recomputed from
 * scratch after every join.
 */
#include <pcl_l1skeleton/graph/piece_joins.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace
{
using pcl::l1skeleton::adjacency;
using pcl::l1skeleton::connectedComponents;
using pcl::l1skeleton::Graph;
using pcl::l1skeleton::PieceJoins;

// Three pieces: the path 0-1-2, the edge 3-4 and the lone node 5.
Graph
threePieces()
{
  Graph g;
  for (int i = 0; i < 6; ++i)
    g.nodes.push_back({static_cast<double>(i), 0.0, 0.0});
  g.edges = {{1, 2}, {0, 1}, {4, 3}};
  return g;
}

// Whether PieceJoins says what the grown graph itself says, for every pair of nodes.
void
expectAgreesWithGraph(PieceJoins& pieces, const Graph& g)
{
  std::vector<int> component;
  connectedComponents(g, component);
  const auto adj = adjacency(g);
  ASSERT_EQ(pieces.adjacency().size(), g.nodes.size());
  for (std::size_t a = 0; a < g.nodes.size(); ++a) {
    auto mine = pieces.adjacency()[a];
    std::sort(mine.begin(), mine.end());
    EXPECT_EQ(mine, adj[a]) << "node " << a;
    EXPECT_EQ(pieces.degree(static_cast<int>(a)), adj[a].size());
    for (std::size_t b = 0; b < g.nodes.size(); ++b)
      EXPECT_EQ(pieces.samePiece(static_cast<int>(a), static_cast<int>(b)), component[a] == component[b])
          << a << " " << b;
  }
}

TEST(PieceJoins, TracksThePiecesAndTheAdjacencyOfTheGraphItGrows)
{
  Graph g = threePieces();
  PieceJoins pieces(g);
  // Before any join: the graph's own adjacency, sorted as adjacency() sorts it.
  EXPECT_EQ(pieces.adjacency(), adjacency(g));
  expectAgreesWithGraph(pieces, g);
  pieces.join(g, 2, 3); // the path and the edge become one piece
  EXPECT_EQ(g.edges.size(), 4u);
  expectAgreesWithGraph(pieces, g);
  const int v = pieces.addNode(g, {9.0, 0.0, 0.0}, 5); // a new node in the lone node's piece
  EXPECT_EQ(v, 6);
  EXPECT_EQ(pieces.degree(v), 0u);
  EXPECT_TRUE(pieces.samePiece(v, 5));
  EXPECT_FALSE(pieces.samePiece(v, 0));
  pieces.join(g, 5, v); // within one piece: nothing merges
  expectAgreesWithGraph(pieces, g);
  pieces.join(g, v, 0); // the last two pieces
  expectAgreesWithGraph(pieces, g);
  EXPECT_TRUE(pieces.samePiece(4, 5));
}

} // namespace
