/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/synthetic/centerline.h>

#include <cstdint>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
/** \brief The union of the tubes of a centerline, with fast inside and segment queries.
 *
 * Point queries look up a uniform grid whose cells list the tubes whose bounding boxes
 * overlap them; segment queries test every tube's bounding sphere, then intersect the
 * segment exactly with the cone and the two half balls of the tubes it may reach.
 * \note Queries are const and safe from several threads at once.
 */
class TubeUnion
{
public:
  /** \brief Build from a centerline that passes checkCenterline (others give an empty union,
   *  which contains nothing). The geometry is copied. */
  explicit TubeUnion(const Centerline& centerline);

  /** \brief True when p is inside some tube by more than depth, i.e. when the clearance of
   *  p to that tube (see tubeClearance) is below -depth.
   * \param[in] p the point
   * \param[in] depth how deep inside counts (>= 0; use a tiny value to ignore points that are
   *  on a surface up to rounding) */
  bool
  contains(const Eigen::Vector3d& p, double depth) const;

  /** \brief True when the segment [from, to] passes through the interior of some tube.
   *  Touching a surface (a segment starting on it and leaving it) is not a hit. */
  bool
  segmentHits(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

  /** \brief Bounding box of the union (see tubeBoundingBox). */
  const Eigen::AlignedBox3d&
  bounds() const
  {
    return bounds_;
  }

  /** \brief Number of tubes (edges). */
  std::size_t
  size() const
  {
    return tubes_.size();
  }

private:
  /** \brief One edge: axis a + s * d for s in [0, length], radius ra + slope * s. */
  struct Tube
  {
    Eigen::Vector3d a;
    Eigen::Vector3d b;
    Eigen::Vector3d d;
    double length;
    double ra;
    double rb;
    double slope;
    Eigen::Vector3d center; //!< centre of a sphere holding the whole solid
    double bound_radius;    //!< radius of that sphere
  };

  static bool
  segmentHitsTube(const Tube& tube, const Eigen::Vector3d& from, const Eigen::Vector3d& dir);

  std::vector<Tube> tubes_;
  Eigen::AlignedBox3d bounds_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_ = 1.0;
  std::int64_t dims_[3] = {0, 0, 0};
  std::vector<std::uint32_t> cell_start_; //!< cell c lists cell_tubes_[cell_start_[c]..[c+1])
  std::vector<std::uint32_t> cell_tubes_;
};

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
