/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * PointLevels: nested halves of the input whose weights keep the sums unbiased, and the
 * level chosen for a radius against the count of a brute-force search, whatever the thread
 * count.
 */
#include <pcl_l1skeleton/contraction/point_levels.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using pcl::l1skeleton::PointLevels;
using pcl::l1skeleton::Points;

TEST(PointLevels, LevelsAreHalvesWeightedByTheirRatio)
{
  const Points q = unit::boxCloud(9000, -1.0, 1.0, 3);
  std::vector<double> w(q.size());
  for (std::size_t j = 0; j < q.size(); ++j)
    w[j] = 1.0 + static_cast<double>(j % 5);
  const unit::BruteForceSearch search(q);
  const PointLevels levels(q, w, search, 7);
  ASSERT_EQ(levels.levels(), 3); // 9000, 4500, 2250 (no level under 2000 points)
  for (int k = 1; k < levels.levels(); ++k) {
    const Points& p = levels.points(k);
    EXPECT_EQ(p.size(), q.size() >> k);
    // Each point of a level is an input point; its weight is 2^k times the input's.
    for (std::size_t i = 0; i < p.size(); ++i) {
      std::size_t j = 0;
      while (j < q.size() && q[j] != p[i])
        ++j;
      ASSERT_LT(j, q.size());
      EXPECT_EQ(levels.weights(k)[i], std::ldexp(w[j], k));
    }
  }
}

TEST(PointLevels, LevelForMatchesBruteForceCountsWhateverTheThreads)
{
  const Points q = unit::boxCloud(40000, -1.0, 1.0, 11);
  const unit::BruteForceSearch search(q);
  const PointLevels levels(q, {}, search, 1);
  const Points positions = unit::boxCloud(1000, -0.8, 0.8, 12);
  for (const double h : {0.05, 0.1, 0.2, 0.4}) {
    // The mean count within h around every 15th position (1000 / 64 probes).
    double total = 0.0;
    int probes = 0;
    for (std::size_t i = 0; i < positions.size(); i += 15, ++probes)
      for (const auto& x : q)
        total += (x - positions[i]).squaredNorm() <= h * h ? 1.0 : 0.0;
    const double mean = total / probes;
    for (const double target : {50.0, 400.0}) {
      const int want = mean > target ? std::min(levels.levels() - 1,
                                                static_cast<int>(std::floor(std::log2(mean / target))))
                                     : 0;
      for (const int threads : {1, 2, 3})
        EXPECT_EQ(levels.levelFor(positions, h, target, threads), want)
            << "h " << h << " target " << target << " threads " << threads;
    }
  }
  // The cases reach past the first level and up to the last.
  EXPECT_EQ(levels.levelFor(positions, 0.05, 400.0, 1), 0);
  EXPECT_EQ(levels.levelFor(positions, 0.4, 50.0, 1), levels.levels() - 1);
}

} // namespace
