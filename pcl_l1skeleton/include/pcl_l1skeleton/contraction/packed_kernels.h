/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/contraction/packed_cloud.h>
#include <pcl_l1skeleton/parameters.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief exp(-t) for t >= 0 in single precision, with a relative error below 1e-6 (and
 *  about exp(-80) for larger t). Branch-free, so that the loops of Eq. (4) that call it
 *  vectorize: with n the integer nearest t / ln 2 and r = t - n ln 2 (in two parts, so that
 *  r keeps its bits), exp(-t) = 2^-n exp(-r), the second factor by its Taylor polynomial of
 *  degree 6 on |r| <= 0.35, the first from its bits. */
inline float
negExp(float t)
{
  const float c = std::min(std::max(t, 0.0f), 80.0f);
  const int n = static_cast<int>(c * 1.44269504088896341f + 0.5f);
  const float fn = static_cast<float>(n);
  // ln 2 = 0.693145751953125 (exact in 16 bits, so fn * it is exact) + 1.42860677e-6.
  const float u = (fn * 0.693145751953125f - c) + fn * 1.42860676533018e-06f; // -r
  float p = 1.0f / 720.0f;
  p = p * u + 1.0f / 120.0f;
  p = p * u + 1.0f / 24.0f;
  p = p * u + 1.0f / 6.0f;
  p = p * u + 0.5f;
  p = p * u + 1.0f;
  p = p * u + 1.0f;
  const std::int32_t bits = (127 - n) * (std::int32_t{1} << 23);
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

/** \brief The sums of the attraction term of Eq. (4): sum_j alpha_ij (q_j - x) and
 *  sum_j alpha_ij, so that the attraction is x + offset / total. */
struct AttractionSums
{
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  double total = 0.0;
};

/** \brief attractionTerm() over the entries of the given runs that lie within h of x, in
 *  single precision: alpha_ij = w_j theta(r_ij) / max(r_ij, 1e-4 h) (L1 median) or
 *  w_j theta(r_ij) (Gaussian mean), w_j the stored weights. */
AttractionSums
packedAttraction(const PackedCloud& cloud,
                 const std::vector<UniformGrid::Run>& runs,
                 const Eigen::Vector3d& x,
                 double h,
                 AttractionWeight weight_kind);

/** \brief What Eq. (2) and the repulsion of Eq. (4) need from the samples around x: with
 *  d = x - x_i' over the entries within h of x except the one of index skip,
 *  covariance = sum theta(|d|) d d^T, offset = sum beta d and total = sum beta,
 *  beta = theta(|d|) / max(|d|, 1e-4 h)^2, and the number of such entries. */
struct SampleSums
{
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  double total = 0.0;
  int neighbors = 0;
};

SampleSums
packedSampleSums(const PackedCloud& samples,
                 const std::vector<UniformGrid::Run>& runs,
                 const Eigen::Vector3d& x,
                 int skip,
                 double h);

/** \brief sum_j theta(|q_j - x|) over the entries of the given runs within h of x, in
 *  single precision: the local density of Section 4.3 at x (an entry at x itself adds
 *  theta(0) = 1 exactly). Stored weights are not used. */
double
packedThetaSum(const PackedCloud& cloud,
               const std::vector<UniformGrid::Run>& runs,
               const Eigen::Vector3d& x,
               double h);

} // namespace l1skeleton
} // namespace pcl
