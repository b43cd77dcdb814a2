/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/inside_test.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace
{
constexpr int kRadiusNeighbors = 24;
// Probes count the points within this multiple of the local radius.
constexpr double kProbeRadiusRatio = 1.5;
// A probe is inside when it sees at least this fraction of what the ends see.
constexpr double kMinCountRatio = 0.2;
// Probes along an edge, whatever its length: enough for any edge the graph steps lay.
constexpr int kMaxSteps = 64;
} // namespace

double
InsideTest::localRadius(const Eigen::Vector3d& x) const
{
  std::vector<int> idx;
  std::vector<double> d2;
  search_.nearestKSearch(x, kRadiusNeighbors, idx, d2);
  if (d2.empty())
    return 0.0;
  return std::sqrt(*std::max_element(d2.begin(), d2.end()));
}

std::size_t
InsideTest::countWithin(const Eigen::Vector3d& x, double radius) const
{
  std::vector<int> idx;
  std::vector<double> d2;
  search_.radiusSearch(x, radius, idx, d2);
  return idx.size();
}

bool
InsideTest::segmentInside(const Eigen::Vector3d& a, double ra, const Eigen::Vector3d& b, double rb) const
{
  const double length = (b - a).norm();
  const double r = std::max(ra, rb);
  if (!(r > 0.0) || length <= r)
    return true; // shorter than the local radius: cannot leave the shape
  const double probe = kProbeRadiusRatio * r;
  const double reference =
      static_cast<double>(std::min(countWithin(a, probe), countWithin(b, probe)));
  // Probes half the smaller radius apart, at least 2 and at most kMaxSteps steps. The count
  // is clamped as a double: a radius near 0 (duplicated points) makes the ratio overflow an
  // int, and the cast of such a value is undefined.
  const double spacing = 0.5 * std::max(std::min(ra, rb), 1e-12);
  const double probes = std::ceil(length / spacing);
  const int steps =
      probes < kMaxSteps ? std::max(static_cast<int>(probes), 2) : kMaxSteps; // NaN: kMaxSteps
  for (int k = 1; k < steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    const Eigen::Vector3d p = a + t * (b - a);
    if (static_cast<double>(countWithin(p, probe)) < kMinCountRatio * reference)
      return false;
  }
  return true;
}

} // namespace l1skeleton
} // namespace pcl
