/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include "cli_summary.h"

#include <numeric>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace cli
{
namespace
{
/** Root of v, halving the path on the way. */
std::size_t
findRoot(std::vector<std::size_t>& parent, std::size_t v)
{
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}
} // namespace

SkeletonSummary
summarize(const CurveSkeleton& skeleton)
{
  SkeletonSummary summary;
  summary.nodes = skeleton.nodes.size();
  summary.edges = skeleton.edges.size();
  summary.branches = skeleton.num_branches;

  std::vector<std::size_t> degree(summary.nodes, 0);
  std::vector<std::size_t> parent(summary.nodes);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  summary.components = summary.nodes;
  for (const pcl::Vertices& edge : skeleton.edges) {
    const auto a = static_cast<std::size_t>(edge.vertices[0]);
    const auto b = static_cast<std::size_t>(edge.vertices[1]);
    ++degree[a];
    ++degree[b];
    const std::size_t ra = findRoot(parent, a), rb = findRoot(parent, b);
    if (ra != rb) {
      parent[ra] = rb;
      --summary.components;
    }
  }
  for (std::size_t v = 0; v < summary.nodes; ++v) {
    const bool known = v < skeleton.node_type.size();
    if (known ? skeleton.node_type[v] == SkeletonNodeType::Junction : degree[v] >= 3)
      ++summary.junctions;
    if (known ? skeleton.node_type[v] == SkeletonNodeType::End : degree[v] == 1)
      ++summary.ends;
  }
  summary.loops = static_cast<long long>(summary.edges) - static_cast<long long>(summary.nodes) +
                  static_cast<long long>(summary.components);
  return summary;
}

} // namespace cli
} // namespace l1skeleton
} // namespace pcl
