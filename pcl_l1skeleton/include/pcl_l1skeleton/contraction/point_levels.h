/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>

#include <cstdint>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Nested random subsets of the input for the attraction term of Eq. (4) at large h.
 *
 * Level 0 is the whole input Q; level k holds the first |Q| / 2^k points of one seeded random
 * permutation, each weighing 2^k times its density weight, so every level estimates the same
 * weighted sums of Eq. (4) without bias. As h grows, a neighbourhood holds thousands of
 * points whose L1-median a few hundred of them determine as well: the contraction at radius h
 * uses the coarsest level that still puts about target_neighbors points in a neighbourhood,
 * which keeps the cost per iteration flat instead of growing with h^2.
 */
class PointLevels
{
public:
  /** \param[in] points the input Q (level 0; must outlive this object)
   *  \param[in] weights per point 1/d_j, or empty for no density weighting
   *  \param[in] search the search over points, to measure neighbourhoods (levelFor())
   *  \param[in] seed seed of the permutation */
  PointLevels(const Points& points,
              const std::vector<double>& weights,
              const NeighborSearch& search,
              std::uint64_t seed);

  /** \brief Number of levels (level k has about |Q| / 2^k points, at least min_points). */
  int
  levels() const
  {
    return static_cast<int>(points_.size()) + 1;
  }

  const Points&
  points(int level) const
  {
    return level == 0 ? base_ : points_[static_cast<std::size_t>(level - 1)];
  }

  /** \brief The weights of a level; empty when there is no density weighting at level 0. */
  const std::vector<double>&
  weights(int level) const
  {
    return level == 0 ? base_weights_ : weights_[static_cast<std::size_t>(level - 1)];
  }

  /** \brief The coarsest level whose neighbourhoods of radius h around the given positions
   *  hold on average at least target_neighbors points (0 when none does), measured at level 0
   *  around up to 64 of the positions, evenly spread through them.
   *  \param[in] threads threads for the probes (0: all cores; the result does not depend on
   *  it) */
  int
  levelFor(const Points& positions, double h, double target_neighbors, int threads = 0) const;

private:
  const Points& base_;
  const std::vector<double>& base_weights_;
  const NeighborSearch& base_search_;
  std::vector<Points> points_;
  std::vector<std::vector<double>> weights_;
};

} // namespace l1skeleton
} // namespace pcl
