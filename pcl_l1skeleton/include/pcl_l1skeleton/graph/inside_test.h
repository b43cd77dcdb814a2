/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>

namespace pcl
{
namespace l1skeleton
{
/** \brief Tells whether a skeleton edge stays inside the shape or jumps across empty space.
 *
 * A point on the skeleton has the shape's surface around it at about the local radius; a
 * point in the void between two parts of the shape has far fewer input points around it
 * than the nodes at the ends of the edge. The test compares, at probes along the edge, the
 * number of input points within 1.5 times the larger local radius of the two ends with the
 * number around the ends themselves. Being relative, it tolerates uniform outliers (which
 * are far sparser than a surface) and non-uniform density (which varies slowly).
 */
class InsideTest
{
public:
  /** \param[in] search radius and k-nearest search over the input points Q; it must
   *  outlive the test */
  explicit InsideTest(const NeighborSearch& search) : search_(search) {}

  /** \brief Local radius of the shape at a skeleton position: the distance to its k-th
   *  nearest input point (k = 24), which for a centred node is about the tube radius. */
  double
  localRadius(const Eigen::Vector3d& x) const;

  /** \brief True when the segment a-b stays in the shape, given the local radii at a and b. */
  bool
  segmentInside(const Eigen::Vector3d& a, double ra, const Eigen::Vector3d& b, double rb) const;

private:
  std::size_t
  countWithin(const Eigen::Vector3d& x, double radius) const;

  const NeighborSearch& search_;
};

} // namespace l1skeleton
} // namespace pcl
