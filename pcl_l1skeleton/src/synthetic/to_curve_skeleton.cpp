/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/to_curve_skeleton.h>

#include <algorithm>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
CurveSkeleton
toCurveSkeleton(const Centerline& centerline)
{
  CurveSkeleton skeleton;
  const std::size_t n = centerline.nodes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = centerline.nodes[i];
    skeleton.nodes.push_back(pcl::PointXYZ(static_cast<float>(p.x()),
                                           static_cast<float>(p.y()),
                                           static_cast<float>(p.z())));
    skeleton.node_radius.push_back(
        static_cast<float>(i < centerline.radius.size() ? centerline.radius[i] : 0.0));
  }
  // Adjacency as (neighbour, edge) pairs, valid edges only.
  std::vector<std::vector<std::pair<int, int>>> adjacency(n);
  for (const Edge& e : centerline.edges) {
    if (e[0] < 0 || e[1] < 0 || static_cast<std::size_t>(e[0]) >= n ||
        static_cast<std::size_t>(e[1]) >= n || e[0] == e[1])
      continue;
    const int k = static_cast<int>(skeleton.edges.size());
    pcl::Vertices v;
    v.vertices = {static_cast<pcl::index_t>(e[0]), static_cast<pcl::index_t>(e[1])};
    skeleton.edges.push_back(v);
    adjacency[e[0]].emplace_back(e[1], k);
    adjacency[e[1]].emplace_back(e[0], k);
  }
  skeleton.node_type.resize(n);
  skeleton.node_branch.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t degree = adjacency[i].size();
    skeleton.node_type[i] = degree == 0   ? SkeletonNodeType::Isolated
                            : degree == 1 ? SkeletonNodeType::End
                            : degree == 2 ? SkeletonNodeType::Interior
                                          : SkeletonNodeType::Junction;
  }

  // Branches: walk from every end or junction along each unused edge through interior nodes.
  std::vector<bool> used(skeleton.edges.size(), false);
  int branch = 0;
  const auto walk = [&](int start, int current, int edge) {
    used[edge] = true;
    if (skeleton.node_type[start] != SkeletonNodeType::Junction)
      skeleton.node_branch[start] = branch;
    // Interior nodes have degree 2: leave each by its other, still unused, edge.
    while (skeleton.node_type[current] == SkeletonNodeType::Interior && current != start) {
      skeleton.node_branch[current] = branch;
      const auto next = std::find_if(adjacency[current].begin(),
                                     adjacency[current].end(),
                                     [&](const std::pair<int, int>& a) { return !used[a.second]; });
      if (next == adjacency[current].end())
        break;
      used[next->second] = true;
      current = next->first;
    }
    if (skeleton.node_type[current] == SkeletonNodeType::End)
      skeleton.node_branch[current] = branch;
    ++branch;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (skeleton.node_type[i] == SkeletonNodeType::Isolated)
      skeleton.node_branch[i] = branch++;
    if (skeleton.node_type[i] == SkeletonNodeType::Interior)
      continue;
    for (const auto& [j, k] : adjacency[i])
      if (!used[k])
        walk(static_cast<int>(i), j, k);
  }
  // What is left are loops made of interior nodes only: one branch each.
  for (std::size_t i = 0; i < n; ++i)
    if (skeleton.node_type[i] == SkeletonNodeType::Interior && skeleton.node_branch[i] < 0)
      walk(static_cast<int>(i), adjacency[i][0].first, adjacency[i][0].second);
  skeleton.num_branches = branch;
  return skeleton;
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
