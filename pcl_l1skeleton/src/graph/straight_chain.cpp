/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/straight_chain.h>

namespace pcl
{
namespace l1skeleton
{
int
layChainInnerNodes(Graph& g,
                   std::vector<double>& radius,
                   int from,
                   Eigen::Vector3d pa,
                   double ra,
                   Eigen::Vector3d pb,
                   double rb,
                   int segments)
{
  int previous = from;
  for (int k = 1; k < segments; ++k) {
    const double t = static_cast<double>(k) / segments;
    g.nodes.push_back(pa + t * (pb - pa));
    radius.push_back(ra + t * (rb - ra));
    const int node = static_cast<int>(g.nodes.size()) - 1;
    g.edges.push_back({previous, node});
    previous = node;
  }
  return previous;
}

} // namespace l1skeleton
} // namespace pcl
