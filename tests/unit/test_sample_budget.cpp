/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * sampleCount and sigmaSmoothingK against values worked out by hand: the ratio, the
 * minimum and an explicit count; K grows with the samples the minimum adds, up to twice.
 */
#include <pcl_l1skeleton/common/sample_budget.h>

#include <gtest/gtest.h>

#include <limits>

namespace
{
using pcl::l1skeleton::Parameters;
using pcl::l1skeleton::sampleCount;
using pcl::l1skeleton::sigmaSmoothingK;

Parameters
budget(int minimum, int count = 0)
{
  Parameters p; // ratio 5%, K = 5
  p.min_sample_count = minimum;
  p.sample_count = count;
  return p;
}

TEST(SampleCount, RatioMinimumAndExplicitCount)
{
  EXPECT_EQ(sampleCount(budget(2000), 100000), 5000u) << "5% when it is above the minimum";
  EXPECT_EQ(sampleCount(budget(2000), 20000), 2000u) << "5% is 1000: raised to the minimum";
  EXPECT_EQ(sampleCount(budget(2000), 1500), 1500u) << "never more than the points";
  EXPECT_EQ(sampleCount(budget(300), 20000), 1000u);
  EXPECT_EQ(sampleCount(budget(2000, 700), 100000), 700u) << "an explicit count wins";
  EXPECT_EQ(sampleCount(budget(2000, 700), 500), 500u);
}

TEST(SigmaSmoothingK, GrowsWithTheSamplesTheMinimumAdds)
{
  // 5% of 100000 = 5000 samples: the paper's K.
  EXPECT_EQ(sigmaSmoothingK(budget(2000), 100000), 5);
  // 30000 points: 1500 by ratio, 2000 drawn: 5 * 2000 / 1500 = 6.67, rounded to 7.
  EXPECT_EQ(sigmaSmoothingK(budget(2000), 30000), 7);
  // 20000 points: twice the ratio's samples, twice K.
  EXPECT_EQ(sigmaSmoothingK(budget(2000), 20000), 10);
  // 5000 points: 8 times the ratio's 250, but at most twice K.
  EXPECT_EQ(sigmaSmoothingK(budget(2000), 5000), 10);
  // An explicit sample count keeps K as given.
  EXPECT_EQ(sigmaSmoothingK(budget(2000, 2000), 20000), 5);
  Parameters k8 = budget(2000);
  k8.sigma_smoothing_k = 8;
  EXPECT_EQ(sigmaSmoothingK(k8, 20000), 16);
  // The largest K a user may set: twice it does not fit in an int, so K stays at most that.
  Parameters huge = budget(2000);
  huge.sigma_smoothing_k = std::numeric_limits<int>::max();
  EXPECT_EQ(sigmaSmoothingK(huge, 20000), std::numeric_limits<int>::max());
}

} // namespace
