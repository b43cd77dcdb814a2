/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/grid_search.h>

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace l1skeleton
{
GridSearch::GridSearch(const Points& points, double base_cell)
  : points_(points), base_cell_(base_cell > 0.0 && std::isfinite(base_cell) ? base_cell : 1.0)
{}

const UniformGrid&
GridSearch::level(int k) const
{
  std::call_once(built_[static_cast<std::size_t>(k)], [&] {
    auto grid = std::make_unique<UniformGrid>();
    // Level 0 answers the many small queries (k-nearest points, local radii, re-centering):
    // its coordinates are kept in cell order. Coarser levels answer a few large
    // queries per stage and read the points through their index, 24 bytes per point less.
    grid->buildView(points_, std::ldexp(base_cell_, k), k == 0);
    grids_[static_cast<std::size_t>(k)] = std::move(grid);
  });
  return *grids_[static_cast<std::size_t>(k)];
}

int
GridSearch::levelForRadius(double radius) const
{
  // The cell nearest above radius / 4: a query then reads at most 9 x 9 rows of cells and
  // about 3.3 times the volume of its ball (rows are contiguous in memory).
  int k = 0;
  if (radius > 4.0 * base_cell_)
    k = static_cast<int>(std::ceil(std::log2(radius / (4.0 * base_cell_))));
  if (!(k >= 0))
    k = 0;
  return std::min(k, kLevels - 1);
}

void
GridSearch::radiusSearch(const Eigen::Vector3d& query,
                         double radius,
                         std::vector<int>& indices,
                         std::vector<double>& sqr_distances) const
{
  level(levelForRadius(radius)).radiusSearch(query, radius, indices, sqr_distances);
}

std::size_t
GridSearch::radiusCount(const Eigen::Vector3d& query, double radius) const
{
  return level(levelForRadius(radius)).radiusCount(query, radius);
}

void
GridSearch::nearestKSearch(const Eigen::Vector3d& query,
                           int k,
                           std::vector<int>& indices,
                           std::vector<double>& sqr_distances) const
{
  level(0).nearestKSearch(query, k, indices, sqr_distances);
}

} // namespace l1skeleton
} // namespace pcl
