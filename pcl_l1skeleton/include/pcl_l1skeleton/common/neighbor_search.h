/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Fixed-radius neighbour queries over a fixed set of points (the input cloud Q).
 *
 * The algorithm only needs radius queries from arbitrary positions (the moving samples).
 * The templated L1MedialSkeleton adapts a user-injected pcl::search::Search to this
 * interface; the building blocks and their tests use the same interface.
 * \note Implementations must be safe for concurrent const queries from several threads.
 */
class NeighborSearch
{
public:
  virtual ~NeighborSearch() = default;

  /** \brief All points within radius of query (inclusive), in any order.
   * \param[in] query the query position
   * \param[in] radius the search radius (> 0)
   * \param[out] indices indices of the points found (into the searched set)
   * \param[out] sqr_distances their squared distances to query */
  virtual void
  radiusSearch(const Eigen::Vector3d& query,
               double radius,
               std::vector<int>& indices,
               std::vector<double>& sqr_distances) const = 0;

  /** \brief The number of points radiusSearch() finds, which a search may count without
   *  listing them (the default lists them).
   * \param[in] query the query position
   * \param[in] radius the search radius (> 0) */
  virtual std::size_t
  radiusCount(const Eigen::Vector3d& query, double radius) const
  {
    std::vector<int> indices;
    std::vector<double> sqr_distances;
    radiusSearch(query, radius, indices, sqr_distances);
    return indices.size();
  }

  /** \brief The k nearest points to query, nearest first (fewer when the set is smaller).
   * \param[in] query the query position
   * \param[in] k how many neighbours
   * \param[out] indices indices of the points found (into the searched set)
   * \param[out] sqr_distances their squared distances to query */
  virtual void
  nearestKSearch(const Eigen::Vector3d& query,
                 int k,
                 std::vector<int>& indices,
                 std::vector<double>& sqr_distances) const = 0;

  /** \brief Number of points in the searched set. */
  virtual std::size_t
  size() const = 0;
};

} // namespace l1skeleton
} // namespace pcl
