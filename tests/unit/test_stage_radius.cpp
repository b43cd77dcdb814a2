/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * nextStageRadius: the paper's schedule exactly (no floor), the default floor's radii worked
 * out by hand, and random schedules against the plain recurrence
 * h_{k+1} = max(h_k + dh, (1 + r) h_k).
 */
#include <pcl_l1skeleton/contraction/stage_radius.h>
#include <pcl_l1skeleton/parameters.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace
{
using pcl::l1skeleton::nextStageRadius;

std::vector<double>
schedule(double h0, double dh, double r, int stages)
{
  std::vector<double> h{h0};
  for (int k = 1; k < stages; ++k)
    h.push_back(nextStageRadius(h.back(), h0, dh, r, k));
  return h;
}

TEST(StageRadius, WithoutAFloorItIsThePapersSchedule)
{
  // h_k = h0 + k dh, to the last bit: the additive radius is not summed stage by stage.
  const double h0 = 0.1536, dh = 0.0768;
  const std::vector<double> h = schedule(h0, dh, 0.0, 40);
  for (int k = 0; k < 40; ++k)
    EXPECT_EQ(h[static_cast<std::size_t>(k)], h0 + static_cast<double>(k) * dh) << "stage " << k;
}

TEST(StageRadius, TheDefaultFloorKeepsThePapersFirstFourRadii)
{
  // dh = h0 / 2 and a floor of 25%: h0, 1.5, 2 and 2.5 h0 (the paper's own steps are 50%,
  // 33% and 25%), then 1.25 times the last radius (the paper's would be 20%, 17%, ...).
  const pcl::l1skeleton::Parameters defaults;
  ASSERT_EQ(defaults.growth_ratio, 0.5);
  ASSERT_EQ(defaults.min_relative_growth, 0.25);
  const std::vector<double> h = schedule(1.0, 0.5, 0.25, 7);
  const std::vector<double> expected{1.0, 1.5, 2.0, 2.5, 3.125, 3.90625, 4.8828125};
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_DOUBLE_EQ(h[k], expected[k]) << "stage " << k;
}

TEST(StageRadius, MatchesTheRecurrenceOnRandomSchedules)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> h0s(1e-3, 10.0), ratios(0.01, 2.0), floors(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double h0 = h0s(rng), dh = ratios(rng) * h0, r = floors(rng);
    SCOPED_TRACE(trial);
    const std::vector<double> h = schedule(h0, dh, r, 25);
    double reference = h0;
    for (int k = 1; k < 25; ++k) {
      reference = std::max(reference + dh, (1.0 + r) * reference);
      const double got = h[static_cast<std::size_t>(k)];
      EXPECT_NEAR(got, reference, 1e-12 * reference) << "stage " << k;
      // Never less than either rule allows.
      EXPECT_GE(got, (1.0 + r) * h[static_cast<std::size_t>(k - 1)]);
      EXPECT_GE(got * (1.0 + 1e-12), h[static_cast<std::size_t>(k - 1)] + dh);
    }
  }
}

} // namespace
