/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/cell_division.h>
#include <pcl_l1skeleton/common/neighbor_search.h>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief A uniform grid over a point set, for fixed-radius queries.
 *
 * Points are bucketed by cell (counting sort, cells in a hash-free dense layout over the
 * occupied bounding box, or hashed when that box is too large for a dense layout), so a
 * query visits only the cells within the radius. Used for the sample-to-sample queries of
 * the contraction, whose points move between iterations and are cheap to re-bucket.
 * \note Queries are const and safe from several threads at once.
 */
class UniformGrid : public NeighborSearch
{
public:
  UniformGrid() = default;

  /** \brief Build the grid over points with the given cell size (> 0). The points are
   *  copied. Non-finite points are never returned by queries. */
  void
  build(const Points& points, double cell_size);

  /** \brief Build the grid over points without copying them: points must outlive the grid
   *  and stay unchanged while it is used.
   *  \param[in] sorted_copy also keep the coordinates in cell order (24 bytes per point),
   *  so that queries stream through memory; without it they read the points through the
   *  index, slower per point, for grids that answer few queries */
  void
  buildView(const Points& points, double cell_size, bool sorted_copy = true);

  /** \brief Index points for radiusRuns() and sortedIndices() only, for callers that keep
   *  their own copy of the points in cell order (PackedCloud): neither the points nor their
   *  coordinates are kept, so radiusSearch() and nearestKSearch() find nothing and size()
   *  is 0. Saves the 24 bytes per point of the sorted coordinates. */
  void
  buildRunsOnly(const Points& points, double cell_size);

  /** \brief Corners of the bounding box of the finite points given to the last build
   *  (lower corner above the upper one when there was none). */
  const Eigen::Vector3d&
  boundsMin() const
  {
    return lo_;
  }
  const Eigen::Vector3d&
  boundsMax() const
  {
    return hi_;
  }

  void
  radiusSearch(const Eigen::Vector3d& query,
               double radius,
               std::vector<int>& indices,
               std::vector<double>& sqr_distances) const override;

  /** \brief radiusSearch()'s count, without listing the points: the cells wholly inside
   *  the ball are counted from the index, and only the points of the others are tested. */
  std::size_t
  radiusCount(const Eigen::Vector3d& query, double radius) const override;

  std::size_t
  size() const override
  {
    return pts_ ? pts_->size() : 0;
  }

  void
  nearestKSearch(const Eigen::Vector3d& query,
                 int k,
                 std::vector<int>& indices,
                 std::vector<double>& sqr_distances) const override
  {
    nearestKSearch(query, k, -1, indices, sqr_distances);
  }

  /** \brief The k nearest points to query, excluding the point of index skip (when >= 0),
   *  nearest first, ties broken by index. Grows the search ball until it holds k points. */
  void
  nearestKSearch(const Eigen::Vector3d& query,
                 int k,
                 int skip,
                 std::vector<int>& indices,
                 std::vector<double>& sqr_distances) const;

  double
  cellSize() const
  {
    return division_.cell();
  }

  /** \brief A range [first, second) of positions in sortedIndices(). */
  using Run = std::array<std::uint32_t, 2>;

  /** \brief The runs of sortedIndices() whose cells meet the ball of the given radius
   *  around query, in ascending order: a superset of the points within the radius, which
   *  radiusSearch() returns in the same order. For loops that keep their own copy of the
   *  points in cell order (single precision, structure of arrays) and stream through it. */
  void
  radiusRuns(const Eigen::Vector3d& query, double radius, std::vector<Run>& runs) const;

  /** \brief The indices of the finite points, sorted by cell (ties by index). */
  const std::vector<int>&
  sortedIndices() const
  {
    return sorted_;
  }

private:
  std::int64_t
  cellKey(std::int64_t ix, std::int64_t iy, std::int64_t iz) const
  {
    return (iz * dims_[1] + iy) * dims_[0] + ix;
  }

  /** The cells of one visit of forEachRun(): cells x0..x1 of the x-row (y, z). */
  struct Row
  {
    std::int64_t x0, x1, y, z;
  };

  /** Calls visit(begin, end, row) for the runs of sortedIndices() that meet the ball. */
  template <typename Visit>
  void
  forEachRun(const Eigen::Vector3d& query, double radius, Visit&& visit) const;

  /** Calls use(point) with point(s) the coordinates of sortedIndices()[s]: from the sorted
   *  copy when there is one, else through the index. */
  template <typename Use>
  auto
  withSortedPoints(Use&& use) const;

  /** The positions in sortedIndices() of the points of cells x0..x1 of the x-row (y, z). */
  std::pair<std::uint32_t, std::uint32_t>
  rowRange(std::int64_t x0, std::int64_t x1, std::int64_t y, std::int64_t z) const;

  void
  visitCells(const Eigen::Vector3d& query,
             double radius,
             std::vector<int>& indices,
             std::vector<double>& sqr_distances) const;

  void
  index(double cell_size, bool keep_coordinates);

  void
  gatherSortedPoints();

  Points owned_;                 // the copy made by build()
  const Points* pts_ = nullptr;  // the points indexed: owned_ or the caller's
  CellDivision division_{1.0}; // the cell size, and x / cell for the cell of a coordinate
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lo_ = Eigen::Vector3d::Ones(), hi_ = Eigen::Vector3d::Zero();
  std::int64_t dims_[3] = {0, 0, 0};
  bool hashed_ = false;
  // Dense layout: cell_start_[c] .. cell_start_[c+1] index into sorted_.
  std::vector<std::uint32_t> cell_start_;
  std::vector<int> sorted_;
  Points sorted_points_; // the coordinates of sorted_, in the same order
  // Hashed layout (very sparse occupancy): sorted keys with their ranges.
  std::vector<std::int64_t> keys_;
  std::vector<std::uint32_t> key_start_;
};

} // namespace l1skeleton
} // namespace pcl
