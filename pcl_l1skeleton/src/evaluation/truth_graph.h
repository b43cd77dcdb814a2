/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Reading a CurveSkeleton as a graph, shared by the metrics and the observability of a
 * truth (private to the evaluation library: not installed).
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
namespace detail
{
using EdgeList = std::vector<std::pair<int, int>>;

inline Eigen::Vector3d
position(const CurveSkeleton& graph, int node)
{
  const pcl::PointXYZ& p = graph.nodes[static_cast<std::size_t>(node)];
  return Eigen::Vector3d(p.x, p.y, p.z);
}

/** The edges that join two distinct existing nodes, each undirected edge once. */
inline EdgeList
structuralEdges(const CurveSkeleton& graph)
{
  const auto num_nodes = static_cast<std::int64_t>(graph.nodes.size());
  EdgeList edges;
  for (const pcl::Vertices& e : graph.edges) {
    if (e.vertices.size() != 2)
      continue;
    const auto a = static_cast<std::int64_t>(e.vertices[0]);
    const auto b = static_cast<std::int64_t>(e.vertices[1]);
    if (a < 0 || b < 0 || a >= num_nodes || b >= num_nodes || a == b)
      continue;
    edges.emplace_back(static_cast<int>(std::min(a, b)), static_cast<int>(std::max(a, b)));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

/** Per node: the tube radius, 0 where unknown or invalid. */
inline std::vector<double>
nodeRadii(const CurveSkeleton& graph)
{
  std::vector<double> radii(graph.nodes.size(), 0.0);
  if (graph.node_radius.size() != graph.nodes.size())
    return radii;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const double r = graph.node_radius[i];
    radii[i] = std::isfinite(r) && r > 0.0 ? r : 0.0;
  }
  return radii;
}

} // namespace detail
} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
