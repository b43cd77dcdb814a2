/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/tube_surface.h>

#include "random_streams.h"
#include "segment_geometry.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
} // namespace

TubeSurfaceSampler::TubeSurfaceSampler(const Centerline& centerline) : tubes_(centerline)
{
  std::string error;
  if (!checkCenterline(centerline, error))
    return;
  // A candidate on its own primitive is on a surface up to rounding; anything deeper than
  // this is really inside another tube.
  tolerance_ = 1e-10 * tubes_.bounds().diagonal().norm();
  double total = 0.0;
  for (const Edge& e : centerline.edges) {
    Cone c;
    c.a = centerline.nodes[e[0]];
    const Eigen::Vector3d ab = centerline.nodes[e[1]] - c.a;
    c.length = ab.norm();
    c.d = ab / c.length;
    const Eigen::Vector3d helper =
        std::abs(c.d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    c.e1 = c.d.cross(helper).normalized();
    c.e2 = c.d.cross(c.e1);
    c.ra = centerline.radius[e[0]];
    c.rb = centerline.radius[e[1]];
    c.slope = (c.rb - c.ra) / c.length;
    // Side of a truncated cone: pi (ra + rb) times the slant height.
    total += kPi * (c.ra + c.rb) * std::sqrt(c.length * c.length + (c.rb - c.ra) * (c.rb - c.ra));
    cumulative_area_.push_back(total);
    cones_.push_back(c);
  }
  balls_.resize(centerline.nodes.size());
  for (std::size_t i = 0; i < centerline.nodes.size(); ++i) {
    balls_[i].center = centerline.nodes[i];
    balls_[i].radius = centerline.radius[i];
  }
  for (const Edge& e : centerline.edges) {
    const Eigen::Vector3d d = (centerline.nodes[e[1]] - centerline.nodes[e[0]]).normalized();
    balls_[e[0]].spokes.push_back({d, centerline.nodes[e[1]], centerline.radius[e[1]]});
    balls_[e[1]].spokes.push_back({-d, centerline.nodes[e[0]], centerline.radius[e[0]]});
  }
  for (const Ball& b : balls_) {
    total += 4.0 * kPi * b.radius * b.radius;
    cumulative_area_.push_back(total);
  }
}

bool
TubeSurfaceSampler::draw(Random& rng, Eigen::Vector3d& point, Eigen::Vector3d& normal) const
{
  if (cumulative_area_.empty())
    return false;
  const double u = rng.uniform() * cumulative_area_.back();
  const std::size_t k = std::min<std::size_t>(
      std::upper_bound(cumulative_area_.begin(), cumulative_area_.end(), u) -
          cumulative_area_.begin(),
      cumulative_area_.size() - 1);
  if (k < cones_.size()) {
    const Cone& c = cones_[k];
    // The side's area up to s grows as ra s + slope s^2 / 2: invert it, in a form without
    // cancellation that is exact for a cylinder too.
    const double v = rng.uniform();
    const double s = v * (c.ra + c.rb) * c.length /
                     (std::sqrt(c.ra * c.ra + v * (c.rb * c.rb - c.ra * c.ra)) + c.ra);
    const Eigen::Vector2d circle = rng.unitCircle();
    const Eigen::Vector3d radial = circle.x() * c.e1 + circle.y() * c.e2;
    point = c.a + s * c.d + (c.ra + c.slope * s) * radial;
    normal = (radial - c.slope * c.d) / std::sqrt(1.0 + c.slope * c.slope);
  }
  else {
    const Ball& b = balls_[k - cones_.size()];
    normal = rng.unitVector();
    point = b.center + b.radius * normal;
    // On the boundary of an edge's solid only beyond that edge's end plane at this node;
    // elsewhere the sphere is not part of any solid's boundary (the cone side is drawn on
    // its own).
    const bool on_a_cap = std::any_of(b.spokes.begin(), b.spokes.end(), [&](const Spoke& s) {
      return normal.dot(s.direction) <= 0.0;
    });
    if (!on_a_cap)
      return false;
    // Most of a node's sphere lies inside its own edges (all of it but a thin lune at a
    // slightly bent polyline vertex): test those first, without the grid.
    const bool inside_own_edge = std::any_of(b.spokes.begin(), b.spokes.end(), [&](const Spoke& s) {
      return detail::tubeClearance(b.center, s.far_end, b.radius, s.far_radius, point) <
             -tolerance_;
    });
    if (inside_own_edge)
      return false;
  }
  return !tubes_.contains(point, tolerance_);
}

Points
sampleTubeSurface(const Centerline& centerline,
                  std::size_t n,
                  std::uint64_t seed,
                  std::vector<Eigen::Vector3d>* normals)
{
  Points points;
  if (normals)
    normals->clear();
  std::string error;
  if (!checkCenterline(centerline, error))
    return points;
  const TubeSurfaceSampler sampler(centerline);
  Random rng(deriveSeed(seed, detail::kSurfaceStream));
  points.reserve(n);
  if (normals)
    normals->reserve(n);
  Eigen::Vector3d p, normal;
  while (points.size() < n) {
    if (!sampler.draw(rng, p, normal))
      continue;
    points.push_back(p);
    if (normals)
      normals->push_back(normal);
  }
  return points;
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
