/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/centerline.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace
{
bool
validEdge(const Edge& e, std::size_t num_nodes)
{
  return e[0] >= 0 && e[1] >= 0 && static_cast<std::size_t>(e[0]) < num_nodes &&
         static_cast<std::size_t>(e[1]) < num_nodes && e[0] != e[1];
}

int
findRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}
} // namespace

bool
checkCenterline(const Centerline& centerline, std::string& error)
{
  const std::size_t num_nodes = centerline.nodes.size();
  std::ostringstream msg;
  if (centerline.edges.empty()) {
    error = "centerline: no edge";
    return false;
  }
  if (centerline.radius.size() != num_nodes) {
    msg << "centerline: " << centerline.radius.size() << " radii for " << num_nodes << " nodes";
    error = msg.str();
    return false;
  }
  for (std::size_t i = 0; i < num_nodes; ++i) {
    if (!centerline.nodes[i].allFinite()) {
      msg << "centerline: node " << i << " is not finite";
      error = msg.str();
      return false;
    }
    const double r = centerline.radius[i];
    if (!(std::isfinite(r) && r > 0.0)) {
      msg << "centerline: radius " << r << " of node " << i << " is not positive and finite";
      error = msg.str();
      return false;
    }
  }
  std::set<std::pair<int, int>> seen;
  std::vector<int> degree(num_nodes, 0);
  for (std::size_t k = 0; k < centerline.edges.size(); ++k) {
    const Edge& e = centerline.edges[k];
    if (!validEdge(e, num_nodes)) {
      msg << "centerline: edge " << k << " (" << e[0] << ", " << e[1]
          << ") does not join two distinct nodes of the " << num_nodes;
      error = msg.str();
      return false;
    }
    if (!seen.emplace(std::min(e[0], e[1]), std::max(e[0], e[1])).second) {
      msg << "centerline: edge " << k << " (" << e[0] << ", " << e[1] << ") appears twice";
      error = msg.str();
      return false;
    }
    const double length = (centerline.nodes[e[1]] - centerline.nodes[e[0]]).norm();
    if (!(length > 0.0)) {
      msg << "centerline: edge " << k << " has zero length";
      error = msg.str();
      return false;
    }
    // A steeper cone would fold its side over the half balls that close it.
    if (!(std::abs(centerline.radius[e[1]] - centerline.radius[e[0]]) < length)) {
      msg << "centerline: the radius changes by more than the length of edge " << k;
      error = msg.str();
      return false;
    }
    ++degree[e[0]];
    ++degree[e[1]];
  }
  for (std::size_t i = 0; i < num_nodes; ++i) {
    if (degree[i] == 0) {
      msg << "centerline: node " << i << " has no edge";
      error = msg.str();
      return false;
    }
  }
  error.clear();
  return true;
}

std::vector<int>
nodeDegrees(const Centerline& centerline)
{
  std::vector<int> degree(centerline.nodes.size(), 0);
  for (const Edge& e : centerline.edges) {
    if (!validEdge(e, degree.size()))
      continue;
    ++degree[e[0]];
    ++degree[e[1]];
  }
  return degree;
}

double
totalLength(const Centerline& centerline)
{
  double length = 0.0;
  for (const Edge& e : centerline.edges)
    if (validEdge(e, centerline.nodes.size()))
      length += (centerline.nodes[e[1]] - centerline.nodes[e[0]]).norm();
  return length;
}

int
numComponents(const Centerline& centerline)
{
  const int n = static_cast<int>(centerline.nodes.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  int components = n;
  for (const Edge& e : centerline.edges) {
    if (!validEdge(e, centerline.nodes.size()))
      continue;
    const int a = findRoot(parent, e[0]);
    const int b = findRoot(parent, e[1]);
    if (a != b) {
      parent[a] = b;
      --components;
    }
  }
  return components;
}

int
numLoops(const Centerline& centerline)
{
  int num_edges = 0;
  for (const Edge& e : centerline.edges)
    if (validEdge(e, centerline.nodes.size()))
      ++num_edges;
  return num_edges - static_cast<int>(centerline.nodes.size()) + numComponents(centerline);
}

int
numJunctions(const Centerline& centerline)
{
  const std::vector<int> degree = nodeDegrees(centerline);
  return static_cast<int>(std::count_if(degree.begin(), degree.end(), [](int d) { return d >= 3; }));
}

int
numEnds(const Centerline& centerline)
{
  const std::vector<int> degree = nodeDegrees(centerline);
  return static_cast<int>(std::count(degree.begin(), degree.end(), 1));
}

Eigen::AlignedBox3d
tubeBoundingBox(const Centerline& centerline)
{
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < centerline.nodes.size(); ++i) {
    const double r = i < centerline.radius.size() ? centerline.radius[i] : 0.0;
    box.extend(centerline.nodes[i] - Eigen::Vector3d::Constant(r));
    box.extend(centerline.nodes[i] + Eigen::Vector3d::Constant(r));
  }
  return box;
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
