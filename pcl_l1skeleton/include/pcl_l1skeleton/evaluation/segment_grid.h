/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/segment_distance.h>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
// The segment distance the grid measures, shared with the library's core.
using pcl::l1skeleton::pointSegmentSqrDistance;

/** \brief The nearest of a fixed set of 3D segments to a query point, exactly.
 *
 * Segments are bucketed in a uniform grid (each one in every cell it passes through), and a
 * query visits rings of cells around its own until no unvisited cell can hold a closer
 * segment, so the answer equals that of a brute-force scan. Cells are about the mean
 * segment length, with at most about a million cells in all.
 * \note Queries are const and safe from several threads at once.
 */
class SegmentGrid
{
public:
  /** \brief The answer to a query: the segment, the parameter of its closest point and the
   *  squared distance; segment is -1 (and sqr_distance infinite) when the grid holds no
   *  segment or the query is not finite. */
  struct Hit
  {
    int segment = -1;
    double t = 0.0;
    double sqr_distance = std::numeric_limits<double>::infinity();
  };

  SegmentGrid() = default;

  /** \brief Build the grid over segments i = [starts[i], ends[i]] (copied).
   * \param[in] starts, ends #S end points each; a segment with a non-finite end point is
   *  never returned (its index stays reserved) */
  void
  build(const std::vector<Eigen::Vector3d>& starts, const std::vector<Eigen::Vector3d>& ends);

  /** \brief The nearest segment to query; ties go to the lowest segment index. */
  Hit
  nearest(const Eigen::Vector3d& query) const;

  /** \brief Every segment with a point within radius of query (each once, by increasing
   *  index), with its closest point; empty for a query or radius that is not finite. */
  void
  within(const Eigen::Vector3d& query, double radius, std::vector<Hit>& hits) const;

  /** \brief Number of segments given to build(). */
  std::size_t
  size() const
  {
    return starts_.size();
  }

private:
  /** \brief Cell coordinate of x along axis, clamped far outside the grid so that it fits
   *  in 64 bits (the clamped ring bounds stay lower bounds, so results stay exact). */
  std::int64_t
  cellCoordinate(double x, int axis) const;

  std::vector<Eigen::Vector3d> starts_, ends_;
  double cell_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::int64_t dims_[3] = {0, 0, 0};
  // cell_start_[c] .. cell_start_[c + 1] index into cell_segments_ (segments of cell c).
  std::vector<std::uint32_t> cell_start_;
  std::vector<int> cell_segments_;
};

} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
