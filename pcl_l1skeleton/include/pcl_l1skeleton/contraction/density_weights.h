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
/** \brief Density weights of Section 4.3: for every input point q_j,
 *  d_j = 1 + sum_{j' != j} theta_hd(|q_j - q_j'|), theta_hd(r) = exp(-r^2 / (h_d/2)^2),
 *  and the returned weight is 1 / d_j, by which q_j's attraction is divided in Eq. (4).
 *
 * Computed in single precision over a grid of the method's own (as the contraction's sums):
 * each d_j is within 1e-6 x max(1, extent / h_d) of its double-precision value, relative
 * (the coordinates are rounded to 2^-24 of the cloud's extent); non-finite points get d_j = 1.
 * \param[in] points the input points Q
 * \param[in] h_d the support radius of the density kernel (h0/2 by default)
 * \param[in] threads number of threads (0: all); the result does not depend on it
 * \return #Q weights in (0, 1] */
std::vector<double>
computeDensityWeights(const Points& points, double h_d, int threads);

/** \brief Outlier-safe density weights: the paper's 1/d_j where d_j >= d_ref, and
 *  d_j / d_ref^2 below it, with d_ref = median(d) / floor_ratio.
 *
 * The paper's weight gives an isolated point (d_j near 1) the pull of tens of surface points:
 * with 5% uniform outliers the outliers inside a neighbourhood then outweigh the surface
 * and drag the skeleton off-centre (measured: median centring error 0.6-0.8 of the tube
 * radius on a torus, Y and helix). Points far sparser than the cloud's typical density are
 * not an under-sampled surface but noise, so their weight falls to zero with their density,
 * continuously at d_ref; where the surface is merely sparse (down to 1/floor_ratio of the
 * median density) the paper's compensation is kept unchanged.
 * \param[in] densities the d_j (1 + sum of theta), as computeDensities returns them
 * \param[in] floor_ratio how many times below the median density d_ref lies (> 1)
 * \return #Q weights */
std::vector<double>
outlierSafeWeights(const std::vector<double>& densities, double floor_ratio);

/** \brief The local densities d_j of Section 4.3 themselves (see computeDensityWeights). */
std::vector<double>
computeDensities(const Points& points, double h_d, int threads);

} // namespace l1skeleton
} // namespace pcl
