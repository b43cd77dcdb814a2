/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/branch_walk.h>
#include <pcl_l1skeleton/common/order_statistics.h>

#include <cstddef>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
BranchWalk
walkBranch(const Graph& g, const std::vector<std::vector<int>>& adj, int start, int first, double max_arc)
{
  BranchWalk w;
  int prev = start, cur = first;
  double arc = 0.0;
  for (;;) {
    arc += (g.nodes[static_cast<std::size_t>(cur)] - g.nodes[static_cast<std::size_t>(prev)]).norm();
    w.nodes.push_back(cur);
    w.arc.push_back(arc);
    const auto& n = adj[static_cast<std::size_t>(cur)];
    if (n.size() != 2) {
      w.reached_junction = n.size() > 2;
      break;
    }
    if (arc >= max_arc || cur == start)
      break;
    const int next = n[0] == prev ? n[1] : n[0];
    prev = cur;
    cur = next;
  }
  return w;
}

double
tubeRadiusBehindEnd(const BranchWalk& walk,
                    const std::vector<std::vector<int>>& adj,
                    const std::vector<double>& radius,
                    double reach)
{
  std::vector<double> radii;
  for (std::size_t k = 0; k < walk.nodes.size(); ++k) {
    const auto v = static_cast<std::size_t>(walk.nodes[k]);
    if (walk.arc[k] <= reach && adj[v].size() == 2)
      radii.push_back(radius[v]);
  }
  return upperMedian(std::move(radii), 0.0);
}

} // namespace l1skeleton
} // namespace pcl
