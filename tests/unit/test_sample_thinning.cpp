/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Thinning of crowded samples: the factor is the largest power of two that keeps the
 * target, only non-branch samples are dropped, about one in k of a crowd stays, repeated
 * thinning compounds, and the verdicts do not depend on the order of the samples.
 */
#include <pcl_l1skeleton/common/sample_subset.h>
#include <pcl_l1skeleton/contraction/sample_thinning.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace
{
using pcl::SampleLabel;
using pcl::l1skeleton::SampleState;
using pcl::l1skeleton::thinCrowdedSamples;
using pcl::l1skeleton::thinningFactor;

SampleState
crowd(std::size_t n)
{
  // Positions do not matter to the verdicts: only labels, counts and indices do.
  return SampleState(pcl::l1skeleton::Points(n, Eigen::Vector3d::Zero()));
}

std::vector<int>
allIndices(const SampleState& s)
{
  std::vector<int> idx(s.size());
  std::iota(idx.begin(), idx.end(), 0);
  return idx;
}

std::size_t
kept(const std::vector<char>& keep)
{
  return static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 1));
}

TEST(SampleThinning, FactorIsTheLargestPowerOfTwoThatKeepsTheTarget)
{
  EXPECT_EQ(thinningFactor(0.0, 150.0), 1u);
  EXPECT_EQ(thinningFactor(299.0, 150.0), 1u);
  EXPECT_EQ(thinningFactor(300.0, 150.0), 2u);
  EXPECT_EQ(thinningFactor(599.0, 150.0), 2u);
  EXPECT_EQ(thinningFactor(600.0, 150.0), 4u);
  EXPECT_EQ(thinningFactor(150.0 * 1024.0, 150.0), 1024u);
  EXPECT_EQ(thinningFactor(150.0 * 1024.0 - 1.0, 150.0), 512u);
  EXPECT_EQ(thinningFactor(std::numeric_limits<double>::quiet_NaN(), 150.0), 1u);
  EXPECT_EQ(thinningFactor(std::numeric_limits<double>::infinity(), 150.0), std::uint64_t{1} << 62);
}

TEST(SampleThinning, UncrowdedSamplesAllStay)
{
  SampleState s = crowd(1000);
  const std::vector<int> counts(s.size(), 299);
  const auto keep = thinCrowdedSamples(s, allIndices(s), counts, 150.0);
  EXPECT_EQ(kept(keep), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.label[i], SampleLabel::NonBranch);
    EXPECT_EQ(s.keep_stride[i], 1u);
  }
}

TEST(SampleThinning, AboutOneInKOfACrowdStays)
{
  for (const int factor : {2, 4, 8}) {
    SampleState s = crowd(8000);
    const std::vector<int> counts(s.size(), 150 * factor);
    const auto keep = thinCrowdedSamples(s, allIndices(s), counts, 150.0);
    const double expected = 8000.0 / factor;
    // The ranks are a fixed hash: a binomial draw of 8000 within 4 standard deviations.
    EXPECT_NEAR(static_cast<double>(kept(keep)), expected, 4.0 * std::sqrt(expected)) << factor;
    for (std::size_t i = 0; i < s.size(); ++i) {
      EXPECT_EQ(keep[i] != 0, s.label[i] != SampleLabel::Removed) << i;
      if (keep[i]) {
        EXPECT_EQ(s.keep_stride[i], static_cast<std::uint64_t>(factor)) << i;
      }
    }
  }
}

TEST(SampleThinning, OnlyNonBranchSamplesAreDropped)
{
  SampleState s = crowd(3000);
  for (std::size_t i = 0; i < s.size(); ++i)
    s.label[i] = i % 3 == 0 ? SampleLabel::Branch : (i % 3 == 1 ? SampleLabel::Bridge : SampleLabel::NonBranch);
  const std::vector<int> counts(s.size(), 1200);
  const auto keep = thinCrowdedSamples(s, allIndices(s), counts, 150.0);
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i % 3 != 2) {
      EXPECT_TRUE(keep[i]) << i;
      EXPECT_NE(s.label[i], SampleLabel::Removed) << i;
      EXPECT_EQ(s.keep_stride[i], 1u) << i;
    }
    dropped += !keep[i];
  }
  EXPECT_GT(dropped, 800u); // 7 in 8 of the 1000 non-branch samples
}

TEST(SampleThinning, RepeatedThinningCompounds)
{
  // A crowd thinned by 2 and then, with the survivors as crowded as before, by 2 again
  // keeps one in 4 of the draw: the second pass must not keep all of the first's survivors
  // (whose ranks already pass a test of one in 2).
  SampleState s = crowd(16000);
  std::vector<int> idx = allIndices(s);
  std::vector<int> counts(idx.size(), 300);
  const auto first = thinCrowdedSamples(s, idx, counts, 150.0);
  std::vector<int> survivors;
  for (std::size_t e = 0; e < idx.size(); ++e)
    if (first[e])
      survivors.push_back(idx[e]);
  counts.assign(survivors.size(), 300);
  const auto second = thinCrowdedSamples(s, survivors, counts, 150.0);
  const double left = static_cast<double>(kept(second));
  EXPECT_NEAR(left, 4000.0, 4.0 * std::sqrt(4000.0));
  for (std::size_t e = 0; e < survivors.size(); ++e)
    if (second[e]) {
      EXPECT_EQ(s.keep_stride[static_cast<std::size_t>(survivors[e])], 4u);
    }
}

TEST(SampleThinning, VerdictsDoNotDependOnTheOrder)
{
  SampleState a = crowd(5000), b = crowd(5000);
  std::vector<int> forward = allIndices(a), backward(forward.rbegin(), forward.rend());
  std::vector<int> counts(forward.size()), counts_back(forward.size());
  for (std::size_t e = 0; e < forward.size(); ++e)
    counts[e] = static_cast<int>(100 + 7 * (e % 200)); // 100 to 1493: factors 1 to 8
  for (std::size_t e = 0; e < backward.size(); ++e)
    counts_back[e] = counts[static_cast<std::size_t>(backward[e])];
  thinCrowdedSamples(a, forward, counts, 150.0);
  thinCrowdedSamples(b, backward, counts_back, 150.0);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.keep_stride, b.keep_stride);
  // And the verdict of each is the rule itself, on its own count and rank.
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::uint64_t k = thinningFactor(counts[i], 150.0);
    const bool stays = (pcl::l1skeleton::indexRank(static_cast<int>(i)) & (k - 1)) == 0;
    EXPECT_EQ(a.label[i] != SampleLabel::Removed, stays) << i;
  }
}

TEST(SampleThinning, AStateBuiltFieldByFieldGetsItsStrides)
{
  SampleState s;
  s.x.assign(600, Eigen::Vector3d::Zero());
  s.label.assign(600, SampleLabel::NonBranch);
  const std::vector<int> counts(600, 600);
  const auto keep = thinCrowdedSamples(s, allIndices(s), counts, 150.0);
  ASSERT_EQ(s.keep_stride.size(), 600u);
  EXPECT_LT(kept(keep), 300u);
  EXPECT_GT(kept(keep), 75u);
}

} // namespace
