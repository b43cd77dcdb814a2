/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Points in double precision. Inside the library every cloud is shifted to the
 *  centre of its bounding box first, so that georeferenced coordinates (1e5 and more) keep
 *  their precision. */
using Points = std::vector<Eigen::Vector3d>;

/** \brief An undirected edge between two node indices. */
using Edge = std::array<int, 2>;

/** \brief A skeleton graph in double precision, in the library's internal frame. */
struct Graph
{
  Points nodes;             //!< #V node positions
  std::vector<Edge> edges;  //!< #E edges (i, j), i != j
};

} // namespace l1skeleton
} // namespace pcl
