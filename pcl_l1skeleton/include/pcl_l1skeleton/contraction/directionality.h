/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Directionality degree of a sample and its principal direction. */
struct Directionality
{
  double sigma = 1.0 / 3.0;                             //!< Eq. (2), in [1/3, 1]
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX(); //!< unit eigenvector of lambda_max
  int neighbors = 0;                                    //!< samples that contributed
};

/** \brief Weighted PCA of the samples around x (Section 4.1):
 *  C = sum_{i'} theta(|x - x_i'|) (x - x_i')^T (x - x_i'), sigma = lambda_2 / (lambda_0 +
 *  lambda_1 + lambda_2) (Eq. 2), over the samples in neighbors (the sample itself excluded
 *  by the caller) whose squared distance is given.
 * \param[in] x the sample position
 * \param[in] samples all sample positions
 * \param[in] neighbors indices of the neighbouring samples (within h)
 * \param[in] h the neighbourhood radius
 * \return sigma and direction; with no neighbour (or all coincident), sigma = 1/3 (no
 *  direction is preferred) and direction = +x */
Directionality
computeDirectionality(const Eigen::Vector3d& x,
                      const Points& samples,
                      const std::vector<int>& neighbors,
                      double h);

/** \brief Eq. (2) from a weighted covariance sum_i' theta(|d|) d d^T already summed over
 *  the given number of neighbours: what computeDirectionality() does after its sum.
 *  \param[in] covariance the weighted covariance
 *  \param[in] neighbors how many samples contributed
 *  \param[in] h the neighbourhood radius (scale of the degeneracy test) */
Directionality
directionalityFromCovariance(const Eigen::Matrix3d& covariance, int neighbors, double h);

/** \brief sigma of Eq. (2) alone from a weighted covariance, by the closed form of the
 *  largest eigenvalue of a symmetric 3x3 matrix (trigonometric solution of its
 *  characteristic cubic) instead of a full eigendecomposition: the contraction needs sigma
 *  at every sample in every iteration, and no direction. Equal to
 *  directionalityFromCovariance(covariance, n, h).sigma up to rounding (tested), and 1/3
 *  for a degenerate matrix as there.
 *  \param[in] covariance the weighted covariance (symmetric)
 *  \param[in] h the neighbourhood radius (scale of the degeneracy test) */
double
sigmaFromCovariance(const Eigen::Matrix3d& covariance, double h);

} // namespace l1skeleton
} // namespace pcl
