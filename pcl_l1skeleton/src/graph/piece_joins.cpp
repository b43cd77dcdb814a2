/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/piece_joins.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>

#include <algorithm>
#include <numeric>

namespace pcl
{
namespace l1skeleton
{
PieceJoins::PieceJoins(const Graph& graph) : adjacency_(pcl::l1skeleton::adjacency(graph))
{
  const int count = connectedComponents(graph, component_);
  parent_.resize(static_cast<std::size_t>(count));
  std::iota(parent_.begin(), parent_.end(), 0);
}

bool
PieceJoins::samePiece(int a, int b)
{
  return unionFindRoot(parent_, component_[static_cast<std::size_t>(a)]) ==
         unionFindRoot(parent_, component_[static_cast<std::size_t>(b)]);
}

void
PieceJoins::join(Graph& graph, int a, int b)
{
  const int ra = unionFindRoot(parent_, component_[static_cast<std::size_t>(a)]);
  const int rb = unionFindRoot(parent_, component_[static_cast<std::size_t>(b)]);
  parent_[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
  graph.edges.push_back({a, b});
  adjacency_[static_cast<std::size_t>(a)].push_back(b);
  adjacency_[static_cast<std::size_t>(b)].push_back(a);
}

int
PieceJoins::addNode(Graph& graph, const Eigen::Vector3d& x, int v)
{
  const int index = static_cast<int>(graph.nodes.size());
  graph.nodes.push_back(x);
  component_.push_back(component_[static_cast<std::size_t>(v)]);
  adjacency_.emplace_back();
  return index;
}

} // namespace l1skeleton
} // namespace pcl
