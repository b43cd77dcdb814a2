/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/recentering/circle_statistics.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace pcl
{
namespace l1skeleton
{
double
median(std::vector<double> values)
{
  if (values.empty())
    return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1)
    return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid)));
}

double
circleRms(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& center, double radius)
{
  if (points.empty())
    return 0.0;
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const double r = (p - center).norm() - radius;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(points.size()));
}

std::vector<Eigen::Vector2d>
trimToCircle(const std::vector<Eigen::Vector2d>& points,
             const Eigen::Vector2d& center,
             double radius,
             double factor)
{
  std::vector<double> residual(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    residual[i] = std::abs((points[i] - center).norm() - radius);
  const double limit = factor * 1.4826 * median(residual);
  std::vector<Eigen::Vector2d> kept;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (residual[i] <= limit)
      kept.push_back(points[i]);
  return kept;
}

double
circleCenterStd(const std::vector<Eigen::Vector2d>& points,
                const Eigen::Vector2d& center,
                double radius)
{
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d d = p - center;
    const double n = d.norm();
    if (!(n > 0.0))
      continue;
    const Eigen::Vector3d row(-d.x() / n, -d.y() / n, -1.0);
    normal += row * row.transpose();
    sum += (n - radius) * (n - radius);
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
  if (points.size() <= 3 || !lu.isInvertible())
    return std::numeric_limits<double>::infinity();
  const Eigen::Matrix3d covariance = sum / static_cast<double>(points.size() - 3) * lu.inverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance.topLeftCorner<2, 2>());
  return std::sqrt(std::max(0.0, eigen.eigenvalues()(1)));
}

double
circleSectorLackOfFit(const std::vector<Eigen::Vector2d>& points,
                      const Eigen::Vector2d& center,
                      double radius,
                      int min_per_sector)
{
  constexpr int kSectors = 8;
  constexpr double kPi = 3.14159265358979323846;
  double sum[kSectors] = {};
  int count[kSectors] = {};
  double sum_sq = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d d = p - center;
    const double e = d.norm() - radius;
    sum_sq += e * e;
    // atan2 is in [-pi, pi]; pi itself joins the last sector.
    const int k = static_cast<int>(std::floor((std::atan2(d.y(), d.x()) + kPi) / (2.0 * kPi / kSectors)));
    const int sector = std::min(std::max(k, 0), kSectors - 1);
    sum[sector] += e;
    ++count[sector];
  }
  if (points.empty() || !(sum_sq > 0.0))
    return 0.0;
  const double rms = std::sqrt(sum_sq / static_cast<double>(points.size()));
  double worst = 0.0;
  for (int k = 0; k < kSectors; ++k)
    if (count[k] >= std::max(min_per_sector, 1)) {
      const double n = static_cast<double>(count[k]);
      worst = std::max(worst, std::abs(sum[k] / n) * std::sqrt(n) / rms);
    }
  return worst;
}

} // namespace l1skeleton
} // namespace pcl
