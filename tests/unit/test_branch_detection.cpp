/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Branch detection of Section 4.2 end to end on sample states laid by hand: a line of
 * samples becomes one branch whether its neighbourhoods are sparse or crowded (where the
 * PCA reads a subset), a ball of samples does not, and the answer does not depend on the
 * thread count. The subset's stride against its definition.
 */
#include <pcl_l1skeleton/branches/branch_growth.h>
#include <pcl_l1skeleton/common/sample_state.h>
#include <pcl_l1skeleton/common/sample_subset.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <limits>
#include <vector>

namespace
{
using pcl::SampleLabel;
using pcl::l1skeleton::detectBranches;
using pcl::l1skeleton::kTargetSampleNeighbors;
using pcl::l1skeleton::Parameters;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::SampleState;
using pcl::l1skeleton::subsetStride;

// count samples evenly along x in [0, 2], in a shuffled order, jittered by `jitter` across.
Points
jitteredLine(int count, double jitter, std::uint64_t seed)
{
  unit::Random rng(seed);
  Points x;
  for (int i = 0; i < count; ++i)
    x.emplace_back(2.0 * i / (count - 1), jitter * rng.normal(), jitter * rng.normal());
  for (std::size_t i = x.size() - 1; i > 0; --i)
    std::swap(x[i], x[static_cast<std::size_t>(rng.uniform() * static_cast<double>(i + 1)) % (i + 1)]);
  return x;
}

int
countLabel(const SampleState& s, SampleLabel label)
{
  int n = 0;
  for (const SampleLabel l : s.label)
    n += l == label ? 1 : 0;
  return n;
}

TEST(SampleSubset, StrideIsTheLargestPowerOfTwoThatKeepsTheTarget)
{
  const double t = kTargetSampleNeighbors;
  EXPECT_EQ(subsetStride(0.0), 1u);
  EXPECT_EQ(subsetStride(2.0 * t - 1.0), 1u);
  EXPECT_EQ(subsetStride(2.0 * t), 2u);
  EXPECT_EQ(subsetStride(4.0 * t - 1.0), 2u);
  EXPECT_EQ(subsetStride(4.0 * t), 4u);
  EXPECT_EQ(subsetStride(1000.0 * t), 512u);
  EXPECT_EQ(subsetStride(std::numeric_limits<double>::quiet_NaN()), 1u);
  // An infinite count ends at a finite stride instead of looping.
  EXPECT_GT(subsetStride(std::numeric_limits<double>::infinity()), 1u);
}

TEST(BranchDetection, ALineIsOneBranchSparseOrCrowded)
{
  Parameters p;
  const double h = 0.3;
  // 400 samples: about 120 within h, every one in the PCA. 6000: about 1800 within h, so
  // the PCA reads a subset (stride 8).
  for (const int count : {400, 6000}) {
    // Straight: jitter of the order of the spacing breaks traces, whose turn test reads
    // the last step alone (a known limit, not what this test is about).
    SampleState s(jitteredLine(count, 0.0, 3));
    ASSERT_EQ(detectBranches(s, h, p), 1) << count;
    ASSERT_EQ(s.branches.size(), 1u);
    // Every sample is on the branch or absorbed into it, but for a few at the very ends,
    // where the neighbourhood is one-sided.
    const int on = countLabel(s, SampleLabel::Branch) + countLabel(s, SampleLabel::Removed);
    EXPECT_GE(on, count * 9 / 10) << count;
    // The chain runs from one end of the line to the other.
    const auto& chain = s.branches.front();
    const double x0 = s.x[static_cast<std::size_t>(chain.front())].x();
    const double x1 = s.x[static_cast<std::size_t>(chain.back())].x();
    EXPECT_GT(std::abs(x1 - x0), 1.6) << count;
  }
}

TEST(BranchDetection, ABallOfSamplesIsNoBranch)
{
  unit::Random rng(4);
  Points x;
  while (x.size() < 4000) {
    const Eigen::Vector3d p = rng.inBox(-0.3, 0.3);
    if (p.norm() <= 0.3)
      x.push_back(p);
  }
  SampleState s(x);
  EXPECT_EQ(detectBranches(s, 0.3, Parameters{}), 0);
  EXPECT_EQ(countLabel(s, SampleLabel::NonBranch), 4000);
}

TEST(BranchDetection, TheThreadCountChangesNothing)
{
  const Points x = jitteredLine(6000, 0.01, 8);
  SampleState one(x), two(x);
  Parameters p1, p2;
  p1.threads = 1;
  p2.threads = 2;
  EXPECT_EQ(detectBranches(one, 0.3, p1), detectBranches(two, 0.3, p2));
  EXPECT_EQ(one.label, two.label);
  EXPECT_EQ(one.branches, two.branches);
}

} // namespace
