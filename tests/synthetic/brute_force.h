/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

// Obvious, slow second implementations that the synthetic-data tests compare against.

#include <pcl_l1skeleton/synthetic/centerline.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace brute
{
using pcl::l1skeleton::synthetic::Centerline;

/** \brief Distance from p to segment [a, b] by the clamped projection. */
inline double
pointSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

/** \brief Minimum over lambda in [0, 1] of f(lambda) for a convex f, by golden-section search. */
template <typename F>
double
minimizeConvex(F f)
{
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 80; ++i) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    }
    else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({f(0.0), f(1.0), f1, f2});
}

/** \brief Distance between segments [p, q] and [a, b]: the distance from a point moving along
 *  [p, q] to [a, b] is convex, so golden-section search finds its minimum. */
inline double
segmentSegment(const Eigen::Vector3d& p,
               const Eigen::Vector3d& q,
               const Eigen::Vector3d& a,
               const Eigen::Vector3d& b)
{
  return minimizeConvex([&](double s) { return pointSegment(p + s * (q - p), a, b); });
}

/** \brief #V by #V shortest distances along the edges (Floyd-Warshall). */
inline std::vector<std::vector<double>>
geodesicMatrix(const Centerline& c)
{
  const std::size_t n = c.nodes.size();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, std::numeric_limits<double>::infinity()));
  for (std::size_t i = 0; i < n; ++i)
    d[i][i] = 0.0;
  for (const auto& e : c.edges) {
    const double w = (c.nodes[e[0]] - c.nodes[e[1]]).norm();
    d[e[0]][e[1]] = d[e[1]][e[0]] = std::min(d[e[0]][e[1]], w);
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

/** \brief Clearance of p to the tube of edge k: distance to its axis minus the radius
 *  interpolated at the clamped projection of p. */
inline double
edgeClearance(const Centerline& c, std::size_t k, const Eigen::Vector3d& p)
{
  const Eigen::Vector3d &a = c.nodes[c.edges[k][0]], &b = c.nodes[c.edges[k][1]];
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  const double ra = c.radius[c.edges[k][0]], rb = c.radius[c.edges[k][1]];
  return (a + t * (b - a) - p).norm() - (ra + t * (rb - ra));
}

/** \brief The largest radius on edge k. */
inline double
edgeRadius(const Centerline& c, std::size_t k)
{
  return std::max(c.radius[c.edges[k][0]], c.radius[c.edges[k][1]]);
}

} // namespace brute
