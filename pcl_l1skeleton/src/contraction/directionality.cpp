/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/contraction/directionality.h>
#include <pcl_l1skeleton/contraction/kernel.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace pcl
{
namespace l1skeleton
{
Directionality
computeDirectionality(const Eigen::Vector3d& x,
                      const Points& samples,
                      const std::vector<int>& neighbors,
                      double h)
{
  Directionality result;
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const int i : neighbors) {
    const Eigen::Vector3d d = x - samples[static_cast<std::size_t>(i)];
    const double w = theta(d.squaredNorm(), h);
    c.noalias() += w * d * d.transpose();
    ++result.neighbors;
  }
  return directionalityFromCovariance(c, result.neighbors, h);
}

Directionality
directionalityFromCovariance(const Eigen::Matrix3d& c, int neighbors, double h)
{
  Directionality result;
  result.neighbors = neighbors;
  const double trace = c.trace();
  // Relative test: coincident samples give a zero matrix, in which no direction exists.
  if (!(trace > 1e-24 * h * h))
    return result;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  const Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0.0); // ascending
  result.sigma = lambda[2] / lambda.sum();
  result.direction = eig.eigenvectors().col(2).normalized();
  return result;
}

double
sigmaFromCovariance(const Eigen::Matrix3d& c, double h)
{
  const double trace = c.trace();
  if (!(trace > 1e-24 * h * h))
    return 1.0 / 3.0;
  // Eigenvalues of A = q I + p B with q = trace / 3 and p^2 = |A - q I|_F^2 / 6: those of B
  // are 2 cos(phi + 2 pi k / 3) with cos(3 phi) = det(B) / 2 (O. K. Smith, 1961).
  const double q = trace / 3.0;
  const double off = c(0, 1) * c(0, 1) + c(0, 2) * c(0, 2) + c(1, 2) * c(1, 2);
  const double p2 = (c(0, 0) - q) * (c(0, 0) - q) + (c(1, 1) - q) * (c(1, 1) - q) +
                    (c(2, 2) - q) * (c(2, 2) - q) + 2.0 * off;
  double largest = q; // a multiple of the identity: three equal eigenvalues
  if (p2 > 0.0) {
    const double p = std::sqrt(p2 / 6.0);
    const Eigen::Matrix3d b = (c - q * Eigen::Matrix3d::Identity()) / p;
    const double r = std::clamp(0.5 * b.determinant(), -1.0, 1.0);
    largest = q + 2.0 * p * std::cos(std::acos(r) / 3.0);
  }
  // As in directionalityFromCovariance: negative rounding of the others counts as 0, so
  // the sum is at least trace; sigma stays in [1/3, 1].
  return std::clamp(largest / trace, 1.0 / 3.0, 1.0);
}

} // namespace l1skeleton
} // namespace pcl
