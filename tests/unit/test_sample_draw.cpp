/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * drawSamples: distinct sorted indices in range, the same for one seed, and every index
 * equally likely (frequencies over many seeds against m / n).
 */
#include <pcl_l1skeleton/common/sample_draw.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
using pcl::l1skeleton::drawSamples;

void
expectDistinctSortedInRange(const std::vector<int>& draw, std::size_t n)
{
  for (std::size_t i = 0; i < draw.size(); ++i) {
    ASSERT_GE(draw[i], 0);
    ASSERT_LT(static_cast<std::size_t>(draw[i]), n);
    if (i > 0) {
      ASSERT_LT(draw[i - 1], draw[i]) << "sorted and distinct";
    }
  }
}

TEST(SampleDraw, UniformDrawIsDistinctSortedAndSeeded)
{
  const auto a = drawSamples(1000, 100, 7);
  ASSERT_EQ(a.size(), 100u);
  expectDistinctSortedInRange(a, 1000);
  EXPECT_EQ(a, drawSamples(1000, 100, 7));
  EXPECT_NE(a, drawSamples(1000, 100, 8));
  EXPECT_EQ(drawSamples(5, 9, 1), (std::vector<int>{0, 1, 2, 3, 4})) << "at most n";
}

// Partial Fisher-Yates: each index is in a draw of m out of n with probability m / n.
// Frequencies over 30,000 seeds, within 4.5 standard deviations.
TEST(SampleDraw, UniformDrawTakesEveryIndexEquallyOften)
{
  const std::size_t n = 10, m = 3;
  const int seeds = 30000;
  std::vector<int> count(n, 0);
  for (int s = 0; s < seeds; ++s)
    for (const int j : drawSamples(n, m, static_cast<std::uint64_t>(s)))
      ++count[static_cast<std::size_t>(j)];
  const double p = static_cast<double>(m) / static_cast<double>(n);
  const double sd = std::sqrt(p * (1.0 - p) / seeds);
  for (std::size_t j = 0; j < n; ++j)
    EXPECT_NEAR(count[j] / static_cast<double>(seeds), p, 4.5 * sd) << "index " << j;
}

} // namespace
