/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/common/uniform_grid.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Smooth sigma over the K nearest samples (Section 4.2): sigma'_i = sum_{j in
 *  Knn(i)} sigma_j / |Knn(i)|, the sample itself counted among its K nearest, "to remove
 *  isolated outliers" of the directionality.
 * \param[in] sigma per sample sigma (samples not in grid are ignored and keep their value)
 * \param[in] members indices of the samples to smooth (the non-branch samples)
 * \param[in] positions all sample positions
 * \param[in] grid a grid over positions holding exactly the members (others non-finite)
 * \param[in] k the K of the paper (5)
 * \param[in] threads threads of the loop over members (0: all cores); the result does not
 *  depend on it
 * \return per-sample smoothed sigma (same size as sigma) */
std::vector<double>
smoothSigma(const std::vector<double>& sigma,
            const std::vector<int>& members,
            const Points& positions,
            const UniformGrid& grid,
            int k,
            int threads = 0);

} // namespace l1skeleton
} // namespace pcl
