/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/common/uniform_grid.h>

#include <cstddef>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief A point set in the cell order of a uniform grid, in single precision, as a
 *  structure of arrays, for the inner loops of the contraction (Eq. 4).
 *
 * A query of the grid gives runs of consecutive entries (UniformGrid::radiusRuns), so the
 * sums of Eq. (4) stream through a few contiguous arrays, four or eight entries per
 * instruction, instead of gathering double-precision points one index at a time.
 * Coordinates are stored relative to the centre of the points' bounding box and divided by
 * scale(), the power of two nearest above the box's largest side: their rounding is
 * relative to the extent of the cloud (about 1e-7 of it), far below any neighbourhood
 * radius the method uses; squared distances neither overflow nor underflow in single
 * precision whatever the units; and a cloud scaled by a power of two is stored as the same
 * floats, so the sums scale exactly with it.
 */
class PackedCloud
{
public:
  /** \brief Index points (non-finite ones are left out) in cells of the given size.
   *  \param[in] points the points (read, not kept: the grid keeps only cells and indices)
   *  \param[in] weights per point weight, or empty for weight 1
   *  \param[in] cell_size the grid cell (> 0) */
  void
  build(const Points& points, const std::vector<double>& weights, double cell_size);

  const UniformGrid&
  grid() const
  {
    return grid_;
  }

  /** \brief Entries, in cell order: position relative to origin(), weight, original index. */
  std::size_t
  size() const
  {
    return grid_.sortedIndices().size();
  }
  const float*
  x() const
  {
    return x_.data();
  }
  const float*
  y() const
  {
    return y_.data();
  }
  const float*
  z() const
  {
    return z_.data();
  }
  const float*
  w() const
  {
    return w_.data();
  }
  const int*
  index() const
  {
    return grid_.sortedIndices().data(); // the grid's cell order is the entries' order
  }

  /** \brief The point the stored coordinates are relative to. */
  const Eigen::Vector3d&
  origin() const
  {
    return origin_;
  }

  /** \brief The unit of the stored coordinates: entry = (point - origin()) / scale(). */
  double
  scale() const
  {
    return scale_;
  }

private:
  UniformGrid grid_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double scale_ = 1.0;
  std::vector<float> x_, y_, z_, w_;
};

} // namespace l1skeleton
} // namespace pcl
