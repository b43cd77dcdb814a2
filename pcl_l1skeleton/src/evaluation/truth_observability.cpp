/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/evaluation/truth_observability.h>
#include "truth_graph.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
namespace
{
constexpr double kMaxSamples = 1e6;

/** \brief The finite points of a cloud bucketed in cubic cells, for counting within a
 *  radius no larger than the cell. */
class PointBuckets
{
public:
  PointBuckets(const pcl::PointCloud<pcl::PointXYZ>& cloud, double cell) : cell_(cell)
  {
    for (const auto& p : cloud.points)
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
        const Eigen::Vector3d x(p.x, p.y, p.z);
        buckets_[key(cellOf(x))].push_back(x);
      }
  }

  /** \brief Points within radius (<= the cell) of x, counting stops at limit. */
  int
  countWithin(const Eigen::Vector3d& x, double radius, int limit) const
  {
    const Eigen::Array3i c = cellOf(x);
    int n = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = buckets_.find(key(c + Eigen::Array3i(dx, dy, dz)));
          if (it == buckets_.end())
            continue;
          for (const Eigen::Vector3d& p : it->second)
            if ((p - x).squaredNorm() <= radius * radius && ++n >= limit)
              return n;
        }
    return n;
  }

private:
  Eigen::Array3i
  cellOf(const Eigen::Vector3d& x) const
  {
    const Eigen::Array3d c = (x.array() / cell_).floor();
    return c.cast<int>();
  }

  static std::int64_t
  key(const Eigen::Array3i& c)
  {
    // 21 bits per axis. Cells 2^21 apart share a bucket, which costs time, never a wrong
    // count: every point is tested by its distance.
    const auto part = [](int v) { return static_cast<std::int64_t>(v & 0x1FFFFF); };
    return part(c.x()) | (part(c.y()) << 21) | (part(c.z()) << 42);
  }

  double cell_;
  std::unordered_map<std::int64_t, std::vector<Eigen::Vector3d>> buckets_;
};

} // namespace

double
unseenFraction(const CurveSkeleton& truth,
               const pcl::PointCloud<pcl::PointXYZ>& cloud,
               const ObservabilityOptions& options)
{
  if (!(options.radius_factor > 0.0) || !std::isfinite(options.radius_factor) ||
      options.min_points < 1 || !(options.sample_spacing_ratio > 0.0) ||
      !std::isfinite(options.sample_spacing_ratio))
    return std::numeric_limits<double>::quiet_NaN();
  const detail::EdgeList edges = detail::structuralEdges(truth);
  const std::vector<double> radii = detail::nodeRadii(truth);
  double total_length = 0.0, largest_radius = 0.0;
  for (const auto& [i, j] : edges) {
    total_length += (detail::position(truth, j) - detail::position(truth, i)).norm();
    largest_radius = std::max({largest_radius, radii[static_cast<std::size_t>(i)],
                               radii[static_cast<std::size_t>(j)]});
  }
  if (!(total_length > 0.0) || !std::isfinite(total_length))
    return 0.0;
  if (!(largest_radius > 0.0))
    return 1.0; // a truth without radii: no ball holds a point
  const PointBuckets buckets(cloud, options.radius_factor * largest_radius);
  double unseen = 0.0;
  for (const auto& [i, j] : edges) {
    const Eigen::Vector3d a = detail::position(truth, i), b = detail::position(truth, j);
    const double ra = radii[static_cast<std::size_t>(i)], rb = radii[static_cast<std::size_t>(j)];
    const double length = (b - a).norm();
    if (!(length > 0.0))
      continue;
    // Never finer than kMaxSamples over the whole truth, whatever the radii (even 0).
    const double spacing = std::max(options.sample_spacing_ratio * std::min(ra, rb),
                                    total_length / kMaxSamples);
    const auto samples = static_cast<int>(std::ceil(length / spacing));
    int unseen_samples = 0;
    for (int k = 0; k < samples; ++k) {
      const double t = (k + 0.5) / samples;
      const double r = options.radius_factor * ((1.0 - t) * ra + t * rb);
      if (buckets.countWithin(a + t * (b - a), r, options.min_points) < options.min_points)
        ++unseen_samples;
    }
    unseen += length * (static_cast<double>(unseen_samples) / samples);
  }
  return std::min(1.0, unseen / total_length);
}

} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
