/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>

#include <Eigen/Eigenvalues>

#include <cstddef>

namespace pcl
{
namespace l1skeleton
{
/** \brief Centroid and principal axes of a set of points: the eigen-decomposition of their
 *  scatter matrix sum (p - c)(p - c)^T about the centroid c. Eigenvalues ascend, so
 *  axes.col(2) is the direction of largest spread (a line's direction) and axes.col(0) that
 *  of the least (a plane's normal). The eigenvalues are those of the scatter, not of the
 *  covariance: divide by count for the latter; ratios of them are the same either way. */
struct PrincipalAxes
{
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero(); // ascending
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();    // unit eigenvectors, by column
  std::size_t count = 0;
};

/** \brief principalAxes() of points[i] for every i of indices (any container of integer
 *  indices: pcl::Indices, std::vector<int>). No index: count 0, zero eigenvalues. */
template <typename IndexRange>
PrincipalAxes
principalAxes(const Points& points, const IndexRange& indices)
{
  PrincipalAxes pa;
  for (const auto i : indices) {
    pa.centroid += points[static_cast<std::size_t>(i)];
    ++pa.count;
  }
  if (pa.count == 0)
    return pa;
  pa.centroid /= static_cast<double>(pa.count);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto i : indices) {
    const Eigen::Vector3d d = points[static_cast<std::size_t>(i)] - pa.centroid;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  pa.eigenvalues = eigen.eigenvalues();
  pa.axes = eigen.eigenvectors();
  return pa;
}

} // namespace l1skeleton
} // namespace pcl
