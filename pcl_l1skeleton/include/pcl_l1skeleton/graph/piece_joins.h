/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief The pieces (connected components) of a skeleton graph while edges are added to it
 *  one at a time, with its adjacency kept up to date.
 *
 * The passes that join pieces or close holes (connectComponents, joinFacingEnds,
 * joinEndsToBranches, joinEndsAlongTubes) each try candidate joins shortest first; whether a
 * candidate links two pieces depends on the joins made before it, and whether it closes a
 * hole on the paths they made (closesHole, boundedPathLength over adjacency()). A union-find
 * over the graph's components answers the first, the adjacency the second.
 */
class PieceJoins
{
public:
  /** \param[in] graph the graph before any join */
  explicit PieceJoins(const Graph& graph);

  /** \brief Whether a and b are in one piece, the joins made so far included. */
  bool
  samePiece(int a, int b);

  /** \brief The adjacency lists of the graph with the joins made so far (sorted as
   *  adjacency() sorts them for the edges of the graph given to the constructor; the edges of
   *  joins appended). */
  const std::vector<std::vector<int>>&
  adjacency() const
  {
    return adjacency_;
  }

  /** \brief Number of edges at v, the joins made so far included. */
  std::size_t
  degree(int v) const
  {
    return adjacency_[static_cast<std::size_t>(v)].size();
  }

  /** \brief Add the edge a-b to graph (the graph given to the constructor, grown only
   *  through this object) and join the pieces of a and b. */
  void
  join(Graph& graph, int a, int b);

  /** \brief Add a node at x to graph, without edges, in the piece of v; returns its index. */
  int
  addNode(Graph& graph, const Eigen::Vector3d& x, int v);

private:
  std::vector<int> component_; // per node its component in the graph given to the constructor
  std::vector<int> parent_;    // union-find over those components
  std::vector<std::vector<int>> adjacency_;
};

} // namespace l1skeleton
} // namespace pcl
