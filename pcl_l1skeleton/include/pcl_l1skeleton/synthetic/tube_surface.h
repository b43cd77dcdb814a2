/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/synthetic/centerline.h>
#include <pcl_l1skeleton/synthetic/random.h>
#include <pcl_l1skeleton/synthetic/tube_union.h>

#include <cstdint>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
/** \brief Draws points uniformly by area on the boundary of a union of tubes.
 *
 * The boundary is made of pieces of two kinds of primitive surfaces: the side of each edge's
 * cone and the sphere of each node (the half balls closing the edges at that node). A
 * candidate is drawn on one primitive chosen with probability proportional to its area, at a
 * uniform position on it; it is kept only when it lies on the boundary of its own solid
 * (for a node's sphere: beyond the end plane of at least one edge of that node) and not
 * strictly inside any tube. Each boundary point then has exactly one primitive that can
 * produce it, so the kept points are uniform by area on the boundary of the union, with no
 * interior walls and no doubled density where half balls overlap at a joint.
 * \note draw() is const: several threads may draw with their own Random.
 */
class TubeSurfaceSampler
{
public:
  /** \brief Build for a centerline that passes checkCenterline (others give an empty
   *  sampler whose draws always fail). */
  explicit TubeSurfaceSampler(const Centerline& centerline);

  /** \brief Draw one candidate.
   * \param[in,out] rng the random stream
   * \param[out] point the candidate
   * \param[out] normal its outward unit normal
   * \return true when the candidate lies on the boundary of the union (keep it), false when
   *  it was rejected (draw again) */
  bool
  draw(Random& rng, Eigen::Vector3d& point, Eigen::Vector3d& normal) const;

  /** \brief The union of tubes, for further queries. */
  const TubeUnion&
  tubes() const
  {
    return tubes_;
  }

  /** \brief Sum of the areas of the primitive surfaces (an upper bound of the boundary's). */
  double
  primitiveArea() const
  {
    return cumulative_area_.empty() ? 0.0 : cumulative_area_.back();
  }

private:
  struct Cone
  {
    Eigen::Vector3d a, d, e1, e2; //!< axis origin, axis direction, two normals to it
    double length, ra, rb, slope;
  };
  /** \brief An edge seen from one of its nodes. */
  struct Spoke
  {
    Eigen::Vector3d direction; //!< unit direction from the node into the edge
    Eigen::Vector3d far_end;   //!< the edge's other node
    double far_radius;         //!< and its radius
  };
  struct Ball
  {
    Eigen::Vector3d center;
    double radius;
    std::vector<Spoke> spokes; //!< the edges of the node
  };

  TubeUnion tubes_;
  std::vector<Cone> cones_;
  std::vector<Ball> balls_;
  std::vector<double> cumulative_area_; //!< cones first, then balls
  double tolerance_ = 0.0;              //!< rounding tolerance of the inside test
};

/** \brief Points uniformly distributed by area on the boundary of the union of tubes of a
 *  centerline (see TubeSurfaceSampler), exactly n of them.
 * \param[in] centerline the centerline (must pass checkCenterline)
 * \param[in] n the number of points
 * \param[in] seed the seed (the same seed gives the same points on every platform)
 * \param[out] normals when not null: the outward unit normal of each point
 * \return the points; empty (and normals empty) for an invalid centerline */
Points
sampleTubeSurface(const Centerline& centerline,
                  std::size_t n,
                  std::uint64_t seed,
                  std::vector<Eigen::Vector3d>* normals = nullptr);

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
