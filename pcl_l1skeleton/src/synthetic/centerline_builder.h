/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

// Internal: incremental construction of the centerlines of the shapes.

#include <pcl_l1skeleton/synthetic/centerline.h>

#include <utility>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace detail
{
class CenterlineBuilder
{
public:
  /** \brief Add a node, return its index. */
  int
  node(const Eigen::Vector3d& position, double radius)
  {
    centerline_.nodes.push_back(position);
    centerline_.radius.push_back(radius);
    return static_cast<int>(centerline_.nodes.size()) - 1;
  }

  /** \brief Join two existing nodes. */
  void
  edge(int a, int b)
  {
    centerline_.edges.push_back({a, b});
  }

  /** \brief Add a node joined to an existing one, return its index. */
  int
  extend(int from, const Eigen::Vector3d& position, double radius)
  {
    const int to = node(position, radius);
    edge(from, to);
    return to;
  }

  /** \brief The centerline built so far (nodes, radii and edges). */
  const Centerline&
  current() const
  {
    return centerline_;
  }

  /** \brief The centerline, moved out of the builder. */
  Centerline
  take()
  {
    return std::move(centerline_);
  }

private:
  Centerline centerline_;
};

} // namespace detail
} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
