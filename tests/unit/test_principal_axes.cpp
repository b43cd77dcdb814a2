/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * principalAxes against a set whose decomposition is known exactly: a box of points
 * symmetric about its centre along three orthogonal axes, rotated and moved, so that its
 * centroid is the centre, its axes are the rotated ones and its scatter eigenvalues are
 * the sums of squares along each; only the indexed points count.
 */
#include <pcl_l1skeleton/common/principal_axes.h>

#include <gtest/gtest.h>

#include <pcl/types.h>

#include <cmath>
#include <vector>

namespace
{
using pcl::l1skeleton::Points;
using pcl::l1skeleton::principalAxes;

// A cross of points at +-1, +-2 along x (scaled by 3), y (by 2) and z (by 1), rotated by R
// and moved to c. Along each axis the sum of squares is 2 (1 + 4) = 10 times the scale
// squared, and the cross has no correlation between its axes.
Points
rotatedCross(const Eigen::Matrix3d& R, const Eigen::Vector3d& c)
{
  Points p;
  const double scale[3] = {3.0, 2.0, 1.0};
  for (int axis = 0; axis < 3; ++axis)
    for (const double t : {-2.0, -1.0, 1.0, 2.0})
      p.push_back(c + R * (t * scale[axis] * Eigen::Vector3d::Unit(axis)));
  return p;
}

TEST(PrincipalAxes, CentroidAxesAndScatterOfARotatedCross)
{
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()) *
       Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d c(5.0, -3.0, 11.0);
  const Points p = rotatedCross(R, c);
  std::vector<int> all(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    all[i] = static_cast<int>(i);
  const auto pa = principalAxes(p, all);
  EXPECT_EQ(pa.count, p.size());
  EXPECT_LT((pa.centroid - c).norm(), 1e-12);
  // Ascending: z's 10, y's 40, x's 90.
  EXPECT_NEAR(pa.eigenvalues[0], 10.0, 1e-9);
  EXPECT_NEAR(pa.eigenvalues[1], 40.0, 1e-9);
  EXPECT_NEAR(pa.eigenvalues[2], 90.0, 1e-9);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(pa.axes.col(k).norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(pa.axes.col(k).dot(R.col(2 - k))), 1.0, 1e-12) << "axis " << k;
  }
}

TEST(PrincipalAxes, OnlyTheIndexedPointsCountWhateverTheIndexType)
{
  Points p = rotatedCross(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  // The x arm only (indices 0..3), through pcl::Indices, with a far point left out.
  p.push_back(Eigen::Vector3d(100.0, 100.0, 100.0));
  const pcl::Indices x_arm{0, 1, 2, 3};
  const auto pa = principalAxes(p, x_arm);
  EXPECT_EQ(pa.count, 4u);
  EXPECT_LT(pa.centroid.norm(), 1e-12);
  EXPECT_NEAR(pa.eigenvalues[2], 90.0, 1e-9);
  EXPECT_NEAR(pa.eigenvalues[1], 0.0, 1e-9);
  EXPECT_NEAR(pa.eigenvalues[0], 0.0, 1e-9);
  EXPECT_NEAR(std::abs(pa.axes.col(2).x()), 1.0, 1e-12);
}

TEST(PrincipalAxes, NoIndexGivesNoSpread)
{
  const Points p = rotatedCross(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Ones());
  const auto pa = principalAxes(p, std::vector<int>{});
  EXPECT_EQ(pa.count, 0u);
  EXPECT_EQ(pa.eigenvalues, Eigen::Vector3d::Zero());
}

} // namespace
