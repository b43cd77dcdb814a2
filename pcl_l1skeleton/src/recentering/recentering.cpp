/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/sample_subset.h>
#include <pcl_l1skeleton/recentering/circle_statistics.h>
#include <pcl_l1skeleton/recentering/ellipse_fit.h>
#include <pcl_l1skeleton/recentering/recentering.h>

#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>

namespace pcl
{
namespace l1skeleton
{
namespace
{
/** An orthonormal basis (u, v) of the plane normal to the unit vector t, chosen from t alone
 *  so that the 2D coordinates are reproducible. */
void
planeBasis(const Eigen::Vector3d& t, Eigen::Vector3d& u, Eigen::Vector3d& v)
{
  // Crossing with the coordinate axis least aligned with t is best conditioned.
  Eigen::Vector3d::Index axis = 0;
  t.cwiseAbs().minCoeff(&axis);
  u = t.cross(Eigen::Vector3d::Unit(axis)).normalized();
  v = t.cross(u);
}

} // namespace

void
thinSection(std::vector<int>& indices, std::size_t max_points)
{
  if (indices.size() > max_points) {
    // The max_points lowest ranks (ties by index): a subset that depends only on the
    // indices present, not on their order, and is spread over the section as evenly as
    // a random draw.
    const auto lower = [](int a, int b) {
      const std::uint64_t ra = indexRank(a), rb = indexRank(b);
      return ra != rb ? ra < rb : a < b;
    };
    std::nth_element(indices.begin(), indices.begin() + static_cast<std::ptrdiff_t>(max_points),
                     indices.end(), lower);
    indices.resize(max_points);
  }
  std::sort(indices.begin(), indices.end());
}

std::string
RecenteringOptions::validate() const
{
  std::ostringstream message;
  if (!(std::isfinite(search_ratio) && search_ratio > 0.0))
    message << "search_ratio is " << search_ratio << ", must be finite and > 0";
  else if (!(std::isfinite(slab_ratio) && slab_ratio > 0.0))
    message << "slab_ratio is " << slab_ratio << ", must be finite and > 0";
  else if (min_points < 5)
    message << "min_points is " << min_points << ", must be >= 5 (an ellipse has 5 unknowns)";
  else if (!(max_axis_ratio >= 1.0)) // infinity allowed: no limit
    message << "max_axis_ratio is " << max_axis_ratio << ", must be >= 1";
  else if (!(max_shift_ratio >= 0.0))
    message << "max_shift_ratio is " << max_shift_ratio << ", must be >= 0";
  else if (!(max_rms_ratio >= 0.0))
    message << "max_rms_ratio is " << max_rms_ratio << ", must be >= 0";
  else if (!(std::isfinite(trim_factor) && trim_factor >= 0.0))
    message << "trim_factor is " << trim_factor << ", must be finite and >= 0 (0: no trimming)";
  else if (!(max_center_std_ratio >= 0.0)) // infinity allowed: no limit
    message << "max_center_std_ratio is " << max_center_std_ratio << ", must be >= 0";
  else if (!(max_ellipse_circle_rms_ratio >= 0.0)) // infinity allowed: always fit the ellipse
    message << "max_ellipse_circle_rms_ratio is " << max_ellipse_circle_rms_ratio
            << ", must be >= 0";
  else if (!(std::isfinite(max_noisy_rms_ratio) && max_noisy_rms_ratio >= 0.0))
    message << "max_noisy_rms_ratio is " << max_noisy_rms_ratio << ", must be finite and >= 0 (0: off)";
  else if (!(max_lack_of_fit >= 0.0)) // infinity allowed: no limit
    message << "max_lack_of_fit is " << max_lack_of_fit << ", must be >= 0";
  else if (max_iterations < 1)
    message << "max_iterations is " << max_iterations << ", must be >= 1";
  else if (max_points < min_points)
    message << "max_points is " << max_points << ", must be >= min_points (" << min_points << ")";
  return message.str();
}

RecenteredNode
recenterNode(const Eigen::Vector3d& x,
             const Eigen::Vector3d& tangent,
             double local_scale,
             const Points& cloud,
             const NeighborSearch& search,
             const RecenteringOptions& options)
{
  RecenteredNode node;
  node.position = x;
  const std::string invalid = options.validate();
  if (!invalid.empty()) {
    PCL_ERROR("[pcl::l1skeleton::recenterNode] options: %s.\n", invalid.c_str());
    return node;
  }
  const double tangent_norm = tangent.norm();
  if (!x.allFinite() || !tangent.allFinite() || !(tangent_norm > 0.0) ||
      !std::isfinite(local_scale) || !(local_scale > 0.0)) {
    PCL_ERROR("[pcl::l1skeleton::recenterNode] x and tangent must be finite, tangent "
              "nonzero and local_scale (%g) finite and > 0.\n",
              local_scale);
    return node;
  }
  const Eigen::Vector3d t = tangent / tangent_norm;
  Eigen::Vector3d u, v;
  planeBasis(t, u, v);

  // The cross-section: candidates near the plane P_x, projected into its (u, v) frame
  // with x at the origin. Sorted indices make the result independent of the search order.
  std::vector<int> indices;
  std::vector<double> sqr_distances;
  search.radiusSearch(x, options.search_ratio * local_scale, indices, sqr_distances);
  const double slab = options.slab_ratio * local_scale;
  std::vector<int> in_slab;
  for (const int index : indices) {
    if (index < 0 || static_cast<std::size_t>(index) >= cloud.size())
      continue;
    const Eigen::Vector3d d = cloud[static_cast<std::size_t>(index)] - x;
    if (d.allFinite() && std::abs(d.dot(t)) < slab)
      in_slab.push_back(index);
  }
  // The fits see a bounded subset; the fallback thickness below sees every point.
  std::vector<int> fitted = in_slab;
  thinSection(fitted, static_cast<std::size_t>(options.max_points));
  const auto project = [&](const std::vector<int>& which) {
    std::vector<Eigen::Vector2d> projected;
    projected.reserve(which.size());
    for (const int index : which) {
      const Eigen::Vector3d d = cloud[static_cast<std::size_t>(index)] - x;
      projected.emplace_back(d.dot(u), d.dot(v));
    }
    return projected;
  };
  const std::vector<Eigen::Vector2d> section = project(fitted);

  const double max_shift = options.max_shift_ratio * local_scale;
  const bool enough = section.size() >= static_cast<std::size_t>(options.min_points);
  const auto accept = [&](const Eigen::Vector2d& fit_center, double a, double b, double rms,
                          double rms_ratio) {
    return b > 0.0 && a <= options.max_axis_ratio * b && fit_center.norm() <= max_shift &&
           rms <= rms_ratio * b;
  };

  // Taubin's algebraic circle refined by the geometric fit.
  const auto fitCircle = [&](const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d& center,
                             double& radius) {
    Eigen::Vector2d start_center;
    double start_radius = 0.0;
    return points.size() >= static_cast<std::size_t>(options.min_points) &&
           fitCircleAlgebraic(points, start_center, start_radius) &&
           fitCircleGeometric(points, start_center, start_radius, center, radius,
                              options.max_iterations);
  };
  const auto take = [&](const Eigen::Vector2d& center, double radius) {
    node.position = x + center.x() * u + center.y() * v;
    node.radius = radius;
    node.moved = true;
    return node;
  };

  Eigen::Vector2d center;
  double radius = 0.0;
  if (enough && fitCircle(section, center, radius)) {
    node.section_radius = radius;
    const double circle_rms = circleRms(section, center, radius); // also the loose test's
    if (circle_rms <= options.max_ellipse_circle_rms_ratio * radius) {
      Ellipse2D circle;
      circle.center = center;
      circle.a = circle.b = radius;
      EllipseFitResult fit;
      const bool converged = fitEllipseGeometric(section, circle, fit, options.max_iterations);
      if (converged &&
          accept(fit.ellipse.center, fit.ellipse.a, fit.ellipse.b, fit.rms, options.max_rms_ratio))
        return take(fit.ellipse.center, std::sqrt(fit.ellipse.a * fit.ellipse.b));
    }
    if (accept(center, radius, radius, circle_rms, options.max_rms_ratio))
      return take(center, radius);
    // Both refused: once more without the points far from the circle, circle only (an
    // ellipse has two more unknowns to drift with), and only where its centre is pinned.
    if (options.trim_factor > 0.0) {
      const std::vector<Eigen::Vector2d> kept =
          trimToCircle(section, center, radius, options.trim_factor);
      Eigen::Vector2d trimmed_center;
      double trimmed_radius = 0.0;
      if (kept.size() < section.size() && 2 * kept.size() >= section.size() &&
          fitCircle(kept, trimmed_center, trimmed_radius) &&
          accept(trimmed_center, trimmed_radius, trimmed_radius,
                 circleRms(kept, trimmed_center, trimmed_radius), options.max_rms_ratio) &&
          circleCenterStd(kept, trimmed_center, trimmed_radius) <=
              options.max_center_std_ratio * trimmed_radius)
        return take(trimmed_center, trimmed_radius);
    }
    // A noisy tube: a loose circle, taken only where it is pinned and is the right model.
    if (accept(center, radius, radius, circle_rms, options.max_noisy_rms_ratio) &&
        circleCenterStd(section, center, radius) <= options.max_center_std_ratio * radius &&
        circleSectorLackOfFit(section, center, radius) <= options.max_lack_of_fit)
      return take(center, radius);
  }

  const std::vector<Eigen::Vector2d> whole = project(in_slab);
  std::vector<double> distances(whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i)
    distances[i] = whole[i].norm();
  node.radius = median(distances);
  return node;
}

} // namespace l1skeleton
} // namespace pcl
