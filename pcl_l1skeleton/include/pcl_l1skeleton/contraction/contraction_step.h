/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/parameters.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief The attraction term of Eq. (4) with density weights (Section 4.3):
 *  sum_j q_j alpha_ij / d_j / sum_j alpha_ij / d_j, alpha_ij = theta(r_ij) / r_ij (L1 median)
 *  or theta(r_ij) (Gaussian mean).
 * \param[in] x current sample position
 * \param[in] points input points Q
 * \param[in] weights per input point 1/d_j, or empty for no density weighting
 * \param[in] neighbors input points within h of x
 * \param[in] sqr_distances their squared distances to x
 * \param[in] h neighbourhood radius
 * \param[in] weight_kind the attraction weight
 * \param[out] total_weight sum_j alpha_ij / d_j (0 when there is no neighbour)
 * \return the weighted centre, or x itself when there is no neighbour */
Eigen::Vector3d
attractionTerm(const Eigen::Vector3d& x,
               const Points& points,
               const std::vector<double>& weights,
               const std::vector<int>& neighbors,
               const std::vector<double>& sqr_distances,
               double h,
               AttractionWeight weight_kind,
               double* total_weight = nullptr);

/** \brief The repulsion term of Eq. (4) without its factor mu sigma_i:
 *  sum_i' (x_i - x_i') beta_ii' / sum_i' beta_ii', beta_ii' = theta(r) / r^2, over the
 *  neighbouring samples (the sample itself excluded by the caller).
 * \return the weighted mean offset, or zero when there is no neighbour */
Eigen::Vector3d
repulsionTerm(const Eigen::Vector3d& x,
              const Points& samples,
              const std::vector<int>& neighbors,
              double h);

/** \brief One fixed-point step of Eq. (4) for one sample:
 *  x' = attraction + mu * sigma * repulsion. mu * sigma < 1/2 must hold (checked by the
 *  parameters). A sample with no input point within h does not move. */
Eigen::Vector3d
contractionStep(const Eigen::Vector3d& x,
                const Points& points,
                const std::vector<double>& weights,
                const std::vector<int>& input_neighbors,
                const std::vector<double>& input_sqr_distances,
                const Points& samples,
                const std::vector<int>& sample_neighbors,
                double sigma,
                double mu,
                double h,
                AttractionWeight weight_kind);

} // namespace l1skeleton
} // namespace pcl
