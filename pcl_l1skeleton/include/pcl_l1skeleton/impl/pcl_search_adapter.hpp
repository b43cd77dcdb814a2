/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>

#include <pcl/point_cloud.h>
#include <pcl/search/search.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief The largest bounding box diagonal of a cloud searched through PclSearchAdapter:
 *  2^60 (about 1.2e18). PCL's searches compare squared distances in float, which overflow
 *  beyond sqrt(FLT_MAX), about 1.8e19, and an infinite distance is never within the radius:
 *  below this bound the squared distance between any two points of the cloud (at most
 *  2^120) and from any query the method makes near it (within a few diagonals) is finite,
 *  whatever the radius. */
constexpr double kMaxInjectedSearchExtent = 1152921504606846976.0; // 2^60

/** \brief The largest coordinate magnitude of a cloud searched through PclSearchAdapter:
 *  2^126 (about 8.5e37). PCL's KdTree (FLANN) splits its cells at (min + max) / 2 in float,
 *  which overflows when both lie beyond half float's range, and then fails an assertion
 *  (fuzz_skeleton's find: two points 1e-6 apart at x = 3e38). */
constexpr double kMaxInjectedSearchCoordinate = 85070591730234615865843651857942052864.0; // 2^126

/** \brief The largest coordinate magnitude of a bounding box [lo, hi]. */
inline double
largestCoordinate(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  return std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
}

/** \brief Whether PclSearchAdapter can search a cloud of this bounding box (user frame):
 *  its diagonal within kMaxInjectedSearchExtent and every coordinate within
 *  kMaxInjectedSearchCoordinate. Beyond either bound PCL's float searches overflow: they
 *  find no neighbours or their KdTree's build asserts. NaN bounds are refused. */
inline bool
injectedSearchCanHold(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  return (hi - lo).norm() <= kMaxInjectedSearchExtent &&
         largestCoordinate(lo, hi) <= kMaxInjectedSearchCoordinate;
}

/** \brief Adapts a pcl::search::Search over the user's cloud to NeighborSearch over the
 *  library's compact, shifted, double-precision copy of the used points.
 *
 * Queries are shifted back to the user's frame and rounded to the point type's float
 * coordinates for the PCL search; results are mapped to compact indices and their
 * distances recomputed in double precision, so far-from-origin clouds lose nothing the
 * float input had not already lost.
 *
 * The cloud must pass injectedSearchCanHold (L1MedialSkeleton::compute refuses it
 * otherwise). Queries are not so bounded: the adapter's contract is that any query, even
 * a non-finite one or one beyond float's range, gets the exact answer without reaching
 * PCL's assertions. compute()'s own queries stay within a few diagonals of the data, so
 * it relies on that only as a safety net; the adapter's unit test checks it directly.
 */
template <typename PointT>
class PclSearchAdapter : public NeighborSearch
{
public:
  /** \param[in] tree the search, whose input is the user's cloud (and indices)
   *  \param[in] points the compact points (internal frame)
   *  \param[in] compact_of_input per point of the user's cloud its compact index, or -1
   *  \param[in] offset internal frame + offset = user frame */
  PclSearchAdapter(const typename pcl::search::Search<PointT>::Ptr& tree,
                   const Points& points,
                   const std::vector<int>& compact_of_input,
                   const Eigen::Vector3d& offset)
    : tree_(tree), points_(points), compact_of_input_(compact_of_input), offset_(offset)
  {}

  void
  radiusSearch(const Eigen::Vector3d& query,
               double radius,
               std::vector<int>& indices,
               std::vector<double>& sqr_distances) const override
  {
    indices.clear();
    sqr_distances.clear();
    if (!query.allFinite()) // no point is within any distance of it; PCL would assert
      return;
    pcl::Indices found;
    std::vector<float> d2;
    // A small margin covers the rounding of the query to float; exact distances decide.
    const double margin = 1e-6 * (offset_.cwiseAbs().maxCoeff() + query.cwiseAbs().maxCoeff()) + 1e-7 * radius;
    tree_->radiusSearch(toPoint(query), radius + margin, found, d2);
    const double r2 = radius * radius;
    for (const auto j : found) {
      const int c = compactIndex(j);
      if (c < 0)
        continue;
      const double dd = (points_[static_cast<std::size_t>(c)] - query).squaredNorm();
      if (dd <= r2) {
        indices.push_back(c);
        sqr_distances.push_back(dd);
      }
    }
  }

  void
  nearestKSearch(const Eigen::Vector3d& query,
                 int k,
                 std::vector<int>& indices,
                 std::vector<double>& sqr_distances) const override
  {
    indices.clear();
    sqr_distances.clear();
    if (k <= 0 || !query.allFinite())
      return;
    pcl::Indices found;
    std::vector<float> d2;
    tree_->nearestKSearch(toPoint(query), k, found, d2);
    for (const auto j : found) {
      const int c = compactIndex(j);
      if (c < 0)
        continue;
      indices.push_back(c);
      sqr_distances.push_back((points_[static_cast<std::size_t>(c)] - query).squaredNorm());
    }
  }

  std::size_t
  size() const override
  {
    return points_.size();
  }

private:
  /** The query in the user's frame, as float. A query beyond float's range (the method
   *  looks a radius past the data, which may lie at the range's edge) is clamped to it:
   *  PCL's searches assert finite queries, and as every point lies within the range, the
   *  clamped query is no farther from any of them, so it finds a superset of the
   *  neighbours, which the exact distances then sift. */
  PointT
  toPoint(const Eigen::Vector3d& q) const
  {
    PointT p;
    constexpr double float_max = std::numeric_limits<float>::max();
    const Eigen::Vector3d u = (q + offset_).cwiseMax(-float_max).cwiseMin(float_max);
    p.x = static_cast<float>(u.x());
    p.y = static_cast<float>(u.y());
    p.z = static_cast<float>(u.z());
    return p;
  }

  int
  compactIndex(pcl::index_t j) const
  {
    if (j < 0 || static_cast<std::size_t>(j) >= compact_of_input_.size())
      return -1;
    return compact_of_input_[static_cast<std::size_t>(j)];
  }

  typename pcl::search::Search<PointT>::Ptr tree_;
  const Points& points_;
  const std::vector<int>& compact_of_input_;
  Eigen::Vector3d offset_;
};

} // namespace l1skeleton
} // namespace pcl
