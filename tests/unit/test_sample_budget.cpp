/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * sampleCount and sigmaSmoothingK against values worked out by hand: the ratio, the
 * minimum and an explicit count; K grows with the samples the minimum adds, up to twice;
 * above 40,000 points the ratio's samples grow as |Q|^(2/3).
 */
#include <pcl_l1skeleton/common/sample_budget.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
using pcl::l1skeleton::Parameters;
using pcl::l1skeleton::ratioSamples;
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
  EXPECT_EQ(sampleCount(budget(2000), 40000), 2000u) << "5% of 40,000: the minimum itself";
  EXPECT_EQ(sampleCount(budget(1000), 30000), 1500u) << "5% when it is above the minimum";
  EXPECT_EQ(sampleCount(budget(2000), 20000), 2000u) << "5% is 1000: raised to the minimum";
  EXPECT_EQ(sampleCount(budget(2000), 1500), 1500u) << "never more than the points";
  EXPECT_EQ(sampleCount(budget(300), 20000), 1000u);
  EXPECT_EQ(sampleCount(budget(2000, 700), 100000), 700u) << "an explicit count wins";
  EXPECT_EQ(sampleCount(budget(2000, 700), 500), 500u);
}

TEST(SampleCount, AboveTheGrowthSizeTheSamplesGrowAsTheTwoThirdsPower)
{
  // 5% up to 40,000 points, continuous there.
  EXPECT_DOUBLE_EQ(ratioSamples(0.05, 40000), 2000.0);
  EXPECT_DOUBLE_EQ(ratioSamples(0.05, 20000), 1000.0);
  EXPECT_NEAR(ratioSamples(0.05, 40001), 2000.0 * std::pow(40001.0 / 40000.0, 2.0 / 3.0), 1e-9);
  // 8 times the points: 4 times the samples (8^(2/3)), whatever the ratio.
  EXPECT_NEAR(ratioSamples(0.05, 320000), 8000.0, 1e-9);
  EXPECT_NEAR(ratioSamples(0.1, 320000), 16000.0, 1e-9);
  // 100K points: 2000 * 2.5^(2/3) = 3684.03; 1M: 2000 * 25^(2/3) = 17099.76.
  EXPECT_EQ(sampleCount(budget(2000), 100000), 3684u);
  EXPECT_EQ(sampleCount(budget(2000), 1000000), 17100u);
  EXPECT_EQ(sampleCount(budget(2000), 320000), 8000u);
  // The minimum and an explicit count still win.
  EXPECT_EQ(sampleCount(budget(30000), 1000000), 30000u);
  EXPECT_EQ(sampleCount(budget(2000, 50000), 1000000), 50000u);
  // The ratio's samples (not 5% of the points) are what K compares with: 30000 drawn against
  // 17100 by ratio, 5 * 1.754 = 8.77, rounded to 9; 5% of 1M (50000) would keep K = 5.
  EXPECT_EQ(sigmaSmoothingK(budget(30000), 1000000), 9);
  EXPECT_EQ(sigmaSmoothingK(budget(2000), 1000000), 5);
}

TEST(SigmaSmoothingK, GrowsWithTheSamplesTheMinimumAdds)
{
  // 3684 samples by ratio at 100,000 points, all drawn: the paper's K.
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
