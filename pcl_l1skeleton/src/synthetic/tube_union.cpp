/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/tube_union.h>

#include "segment_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace
{
// Enough cells that a cell lists few tubes, few enough that the grid stays small (a few MB)
// for long thin shapes or very many tubes.
constexpr std::int64_t kMaxCellsPerAxis = 256;
constexpr double kMaxCells = 1 << 21;

/** \brief The part [lo, hi] of [0, 1] where s0 + lambda * ds lies in [smin, smax]; false
 *  when it is empty. */
bool
clipToSlab(double s0, double ds, double smin, double smax, double& lo, double& hi)
{
  lo = 0.0;
  hi = 1.0;
  if (ds == 0.0)
    return s0 >= smin && s0 <= smax;
  double a = (smin - s0) / ds, b = (smax - s0) / ds;
  if (a > b)
    std::swap(a, b);
  lo = std::max(lo, a);
  hi = std::min(hi, b);
  return lo <= hi;
}

/** \brief Whether the quadratic a x^2 + b x + c is negative somewhere on [lo, hi]: its
 *  minimum there is at an end or, when convex, at the vertex. */
bool
negativeOn(double a, double b, double c, double lo, double hi)
{
  const auto q = [&](double x) { return (a * x + b) * x + c; };
  if (q(lo) < 0.0 || q(hi) < 0.0)
    return true;
  if (a > 0.0) {
    const double v = -b / (2.0 * a);
    return v > lo && v < hi && q(v) < 0.0;
  }
  return false;
}
} // namespace

TubeUnion::TubeUnion(const Centerline& centerline)
{
  std::string error;
  if (!checkCenterline(centerline, error))
    return;
  bounds_ = tubeBoundingBox(centerline);
  for (const Edge& e : centerline.edges) {
    Tube t;
    t.a = centerline.nodes[e[0]];
    t.b = centerline.nodes[e[1]];
    t.length = (t.b - t.a).norm();
    t.d = (t.b - t.a) / t.length;
    t.ra = centerline.radius[e[0]];
    t.rb = centerline.radius[e[1]];
    t.slope = (t.rb - t.ra) / t.length;
    // The cone lies within its end circles' hull and each half ball within its node's ball.
    t.center = 0.5 * (t.a + t.b);
    t.bound_radius = 0.5 * t.length + std::max(t.ra, t.rb);
    tubes_.push_back(t);
  }

  // Grid of about one tube per cell over the bounding box.
  const Eigen::Vector3d extent = bounds_.sizes();
  const double volume = extent.prod();
  cell_ = std::cbrt(volume / static_cast<double>(tubes_.size()));
  cell_ = std::max({cell_,
                    extent.maxCoeff() / static_cast<double>(kMaxCellsPerAxis),
                    std::cbrt(volume / kMaxCells)});
  origin_ = bounds_.min();
  for (int k = 0; k < 3; ++k)
    dims_[k] = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::ceil(extent[k] / cell_)), 1, kMaxCellsPerAxis);
  const auto cellRange = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int k) {
    const auto clampIndex = [&](double x) {
      return std::clamp<std::int64_t>(
          static_cast<std::int64_t>(std::floor((x - origin_[k]) / cell_)), 0, dims_[k] - 1);
    };
    return std::make_pair(clampIndex(lo[k]), clampIndex(hi[k]));
  };
  const std::size_t num_cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
  cell_start_.assign(num_cells + 1, 0);
  // Two passes (count, then fill) of every tube over the cells of its bounding box.
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::uint32_t> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < num_cells; ++c)
        cell_start_[c + 1] += cell_start_[c];
      cell_tubes_.resize(cell_start_[num_cells]);
      fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    }
    for (std::size_t i = 0; i < tubes_.size(); ++i) {
      const Tube& t = tubes_[i];
      const double r = std::max(t.ra, t.rb);
      const Eigen::Vector3d lo = t.a.cwiseMin(t.b) - Eigen::Vector3d::Constant(r);
      const Eigen::Vector3d hi = t.a.cwiseMax(t.b) + Eigen::Vector3d::Constant(r);
      const auto [x0, x1] = cellRange(lo, hi, 0);
      const auto [y0, y1] = cellRange(lo, hi, 1);
      const auto [z0, z1] = cellRange(lo, hi, 2);
      for (std::int64_t z = z0; z <= z1; ++z)
        for (std::int64_t y = y0; y <= y1; ++y)
          for (std::int64_t x = x0; x <= x1; ++x) {
            const std::size_t c = static_cast<std::size_t>((z * dims_[1] + y) * dims_[0] + x);
            if (pass == 0)
              ++cell_start_[c + 1];
            else
              cell_tubes_[fill[c]++] = static_cast<std::uint32_t>(i);
          }
    }
  }
}

bool
TubeUnion::contains(const Eigen::Vector3d& p, double depth) const
{
  if (tubes_.empty() || !bounds_.contains(p))
    return false;
  std::int64_t index[3];
  for (int k = 0; k < 3; ++k)
    index[k] = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::floor((p[k] - origin_[k]) / cell_)), 0, dims_[k] - 1);
  const std::size_t c =
      static_cast<std::size_t>((index[2] * dims_[1] + index[1]) * dims_[0] + index[0]);
  for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
    const Tube& t = tubes_[cell_tubes_[k]];
    if (detail::tubeClearance(t.a, t.b, t.ra, t.rb, p) < -depth)
      return true;
  }
  return false;
}

bool
TubeUnion::segmentHits(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const
{
  const Eigen::Vector3d dir = to - from;
  for (const Tube& t : tubes_) {
    // Cheap rejection by the bounding sphere.
    const double lambda = dir.squaredNorm() > 0.0
                              ? std::clamp((t.center - from).dot(dir) / dir.squaredNorm(), 0.0, 1.0)
                              : 0.0;
    if ((from + lambda * dir - t.center).squaredNorm() >= t.bound_radius * t.bound_radius)
      continue;
    if (segmentHitsTube(t, from, dir))
      return true;
  }
  return false;
}

bool
TubeUnion::segmentHitsTube(const Tube& t, const Eigen::Vector3d& from, const Eigen::Vector3d& dir)
{
  // Points from + lambda * dir, lambda in [0, 1]; s is their coordinate along the axis.
  const Eigen::Vector3d w0 = from - t.a;
  const double s0 = w0.dot(t.d), ds = dir.dot(t.d);
  double lo, hi;
  // Cone: s in [0, L] and |perpendicular part|^2 - (ra + slope * s)^2 < 0, a quadratic in
  // lambda; computed from the perpendicular parts directly to avoid cancellation.
  if (clipToSlab(s0, ds, 0.0, t.length, lo, hi)) {
    const Eigen::Vector3d p0 = w0 - s0 * t.d, pd = dir - ds * t.d;
    const double r0 = t.ra + t.slope * s0, rd = t.slope * ds;
    if (negativeOn(pd.squaredNorm() - rd * rd,
                   2.0 * (p0.dot(pd) - r0 * rd),
                   p0.squaredNorm() - r0 * r0,
                   lo,
                   hi))
      return true;
  }
  // Half ball at a (s <= 0) and at b (s >= L).
  const double inf = std::numeric_limits<double>::infinity();
  if (clipToSlab(s0, ds, -inf, 0.0, lo, hi) &&
      negativeOn(dir.squaredNorm(), 2.0 * w0.dot(dir), w0.squaredNorm() - t.ra * t.ra, lo, hi))
    return true;
  const Eigen::Vector3d v0 = from - t.b;
  return clipToSlab(s0, ds, t.length, inf, lo, hi) &&
         negativeOn(dir.squaredNorm(), 2.0 * v0.dot(dir), v0.squaredNorm() - t.rb * t.rb, lo, hi);
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
