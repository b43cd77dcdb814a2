/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/contraction/directionality.h>
#include <pcl_l1skeleton/contraction/kernel.h>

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

} // namespace l1skeleton
} // namespace pcl
