/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * pointsAhead against a brute-force reference on random clouds (every point tested for the
 * ball, the half-space and the tube), and on points placed on the boundaries by hand.
 */
#include <pcl_l1skeleton/common/points_ahead.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace
{
using pcl::l1skeleton::Points;
using pcl::l1skeleton::pointsAhead;
using unit::BruteForceSearch;

TEST(PointsAhead, MatchesEveryPointTestedByHand)
{
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Points cloud = unit::boxCloud(3000, -1.0, 1.0, seed);
    const BruteForceSearch search(cloud);
    unit::Random rng(100 + seed);
    const Eigen::Vector3d origin = rng.inBox(-0.3, 0.3);
    const Eigen::Vector3d d = rng.inBox(-1.0, 1.0).normalized();
    const double ball = 0.8, tube = 0.25;
    std::vector<double> expected;
    for (const Eigen::Vector3d& q : cloud) {
      const Eigen::Vector3d v = q - origin;
      const double t = v.dot(d);
      if (v.norm() <= ball && t > 0.0 && (v - t * d).norm() <= tube)
        expected.push_back(t);
    }
    std::sort(expected.begin(), expected.end());
    ASSERT_GT(expected.size(), 20u);
    std::vector<double> got{42.0}; // replaced, not appended to
    pointsAhead(cloud, search, origin, d, ball, tube, got);
    EXPECT_EQ(got, expected) << "seed " << seed;
  }
}

TEST(PointsAhead, OnTheBoundaries)
{
  // Along +z from the origin: behind, level with the origin, outside the tube, beyond the
  // ball, on the tube's wall and inside.
  const Points cloud = {{0, 0, -0.5}, {0.1, 0, 0}, {0.5, 0, 0.5}, {0, 0, 1.5}, {0.2, 0, 0.7}, {0, 0.1, 0.3}};
  const BruteForceSearch search(cloud);
  std::vector<double> t;
  pointsAhead(cloud, search, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 0.2, t);
  EXPECT_EQ(t, (std::vector<double>{0.3, 0.7}));
}

TEST(PointsAhead, NothingForAnEmptyBall)
{
  const Points cloud = {{0, 0, 0.5}};
  const BruteForceSearch search(cloud);
  std::vector<double> t{1.0};
  pointsAhead(cloud, search, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.0, 0.2, t);
  EXPECT_TRUE(t.empty());
  pointsAhead(cloud, search, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.4, 0.2, t);
  EXPECT_TRUE(t.empty());
}

} // namespace
