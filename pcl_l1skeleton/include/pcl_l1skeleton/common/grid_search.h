/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/uniform_grid.h>

#include <array>
#include <memory>
#include <mutex>

namespace pcl
{
namespace l1skeleton
{
/** \brief Fixed-radius and k-nearest queries over a fixed point set through uniform grids
 *  whose cell doubles from level to level.
 *
 * The contraction asks for neighbourhoods of radius h, and h grows stage by stage: a query
 * of radius r goes to the grid whose cell is the smallest power-of-two multiple of the base
 * cell that is at least r / 4, so it reads at most 9 x 9 rows of cells, about 3.3 times the
 * volume of its ball, whatever r is. Levels are
 * built on first use (under a lock) and reference the points without copying them; only
 * level 0, which answers the many small queries (k-nearest points, local radii), keeps a
 * copy of them in cell order.
 * \note All queries are const and safe from several threads at once.
 */
class GridSearch : public NeighborSearch
{
public:
  /** \param[in] points the points searched (must outlive this object, unchanged)
   *  \param[in] base_cell the cell of level 0 (> 0), about the smallest query radius */
  GridSearch(const Points& points, double base_cell);

  void
  radiusSearch(const Eigen::Vector3d& query,
               double radius,
               std::vector<int>& indices,
               std::vector<double>& sqr_distances) const override;

  std::size_t
  radiusCount(const Eigen::Vector3d& query, double radius) const override;

  void
  nearestKSearch(const Eigen::Vector3d& query,
                 int k,
                 std::vector<int>& indices,
                 std::vector<double>& sqr_distances) const override;

  std::size_t
  size() const override
  {
    return points_.size();
  }

private:
  static constexpr int kLevels = 48;

  const UniformGrid&
  level(int k) const;

  /** The level that answers a query of the given radius. */
  int
  levelForRadius(double radius) const;

  const Points& points_;
  double base_cell_;
  mutable std::array<std::once_flag, kLevels> built_;
  mutable std::array<std::unique_ptr<UniformGrid>, kLevels> grids_;
};

} // namespace l1skeleton
} // namespace pcl
