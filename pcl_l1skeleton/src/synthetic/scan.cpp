/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/random.h>
#include <pcl_l1skeleton/synthetic/scan.h>
#include <pcl_l1skeleton/synthetic/tube_surface.h>

#include "random_streams.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
// Density ratio between the two sides of the shape at nonuniform = 1.
constexpr double kDensityRatio = 20.0;

/** \brief Keep probability of the density variation: exp-linear along a direction. */
class DensityRamp
{
public:
  DensityRamp(const Centerline& centerline, double strength, std::uint64_t seed)
  {
    Random rng(deriveSeed(seed, detail::kDensityStream));
    direction_ = rng.unitVector();
    // The extent of the union along the direction: its node balls bound the cones too.
    lo_ = std::numeric_limits<double>::infinity();
    double hi = -lo_;
    for (std::size_t i = 0; i < centerline.nodes.size(); ++i) {
      const double x = centerline.nodes[i].dot(direction_);
      lo_ = std::min(lo_, x - centerline.radius[i]);
      hi = std::max(hi, x + centerline.radius[i]);
    }
    span_ = hi - lo_;
    rate_ = strength * std::log(kDensityRatio) / span_;
  }

  /** \brief 1 on the dense side, 20^-strength on the other. */
  double
  probability(const Eigen::Vector3d& p) const
  {
    return std::exp(-rate_ * (span_ - (p.dot(direction_) - lo_)));
  }

private:
  Eigen::Vector3d direction_;
  double lo_ = 0.0, span_ = 1.0, rate_ = 0.0;
};
} // namespace

std::vector<Eigen::Vector3d>
scanViewpoints(const Centerline& centerline, int views, std::uint64_t seed)
{
  std::vector<Eigen::Vector3d> viewpoints;
  if (views <= 0 || centerline.nodes.empty())
    return viewpoints;
  const Eigen::AlignedBox3d box = tubeBoundingBox(centerline);
  const double distance = box.diagonal().norm(); // the box's corners are half of it away
  Random rng(deriveSeed(seed, detail::kViewStream));
  const double start = rng.uniform(0.0, 2.0 * kPi);
  const double elevation = 30.0 * kPi / 180.0;
  for (int k = 0; k < views; ++k) {
    const double azimuth = start + 2.0 * kPi * k / views;
    const double up = (k % 2 == 0 ? 1.0 : -1.0) * elevation;
    viewpoints.push_back(box.center() + distance * Eigen::Vector3d(std::cos(up) * std::cos(azimuth),
                                                                   std::cos(up) * std::sin(azimuth),
                                                                   std::sin(up)));
  }
  return viewpoints;
}

bool
isVisible(const TubeUnion& tubes,
          const Eigen::Vector3d& point,
          const Eigen::Vector3d& normal,
          const Eigen::Vector3d& viewpoint)
{
  const Eigen::Vector3d to_view = viewpoint - point;
  if (!(normal.dot(to_view) > 0.0))
    return false;
  // Start just off the surface so that the point's own tube does not count as a hit.
  const double offset = 1e-9 * tubes.bounds().diagonal().norm();
  return !tubes.segmentHits(point + offset * to_view.normalized(), viewpoint);
}

Points
makeScan(const Centerline& centerline,
         std::size_t n,
         const Degradation& degradation,
         std::uint64_t seed)
{
  Points points;
  std::string error;
  if (!checkCenterline(centerline, error) || !checkDegradation(degradation, error))
    return points;
  const std::size_t num_outliers = std::min<std::size_t>(
      n, static_cast<std::size_t>(std::llround(degradation.outliers * static_cast<double>(n))));
  const std::size_t num_surface = n - num_outliers;

  const TubeSurfaceSampler sampler(centerline);
  const std::vector<Eigen::Vector3d> viewpoints =
      scanViewpoints(centerline, degradation.views, seed);
  const DensityRamp ramp(centerline, degradation.nonuniform, seed);
  // The stream of sampleTubeSurface: a clean scan is a shuffled surface sample of the seed.
  Random surface_rng(deriveSeed(seed, detail::kSurfaceStream));
  Random keep_rng(deriveSeed(seed, detail::kKeepStream));
  points.reserve(n);
  Eigen::Vector3d p, normal;
  while (points.size() < num_surface) {
    if (!sampler.draw(surface_rng, p, normal))
      continue;
    // One keep draw per surface candidate, used or not, so the decisions stay aligned.
    const double keep = keep_rng.uniform();
    if (degradation.nonuniform > 0.0 && !(keep < ramp.probability(p)))
      continue;
    if (!viewpoints.empty() &&
        std::none_of(viewpoints.begin(), viewpoints.end(), [&](const Eigen::Vector3d& v) {
          return isVisible(sampler.tubes(), p, normal, v);
        }))
      continue;
    points.push_back(p);
  }

  const Eigen::AlignedBox3d box = sampler.tubes().bounds();
  if (degradation.noise > 0.0) {
    const double sigma = degradation.noise * box.diagonal().norm();
    Random noise_rng(deriveSeed(seed, detail::kNoiseStream));
    for (Eigen::Vector3d& q : points) {
      const double x = noise_rng.normal(), y = noise_rng.normal(), z = noise_rng.normal();
      q += sigma * Eigen::Vector3d(x, y, z);
    }
  }

  Random outlier_rng(deriveSeed(seed, detail::kOutlierStream));
  const Eigen::Vector3d lo = box.center() - 0.55 * box.sizes();
  const Eigen::Vector3d size = 1.1 * box.sizes();
  for (std::size_t i = 0; i < num_outliers; ++i) {
    const double x = outlier_rng.uniform(), y = outlier_rng.uniform(), z = outlier_rng.uniform();
    points.push_back(lo + Eigen::Vector3d(x, y, z).cwiseProduct(size));
  }

  // Fisher-Yates with our own index mapping (std::shuffle differs between libraries).
  Random shuffle_rng(deriveSeed(seed, detail::kShuffleStream));
  for (std::size_t i = points.size(); i > 1; --i)
    std::swap(points[i - 1], points[shuffle_rng.index(i)]);
  return points;
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
