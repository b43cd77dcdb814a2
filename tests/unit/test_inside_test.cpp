/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * InsideTest::segmentInside on a rod of exact rings with a gap cut out of it: a segment
 * along the rod stays inside, one across the gap leaves the data, whatever the radii given
 * at its ends (a radius near 0 is what duplicated points give localRadius).
 */
#include <pcl_l1skeleton/common/grid_search.h>
#include <pcl_l1skeleton/graph/inside_test.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
using pcl::l1skeleton::GridSearch;
using pcl::l1skeleton::InsideTest;
using pcl::l1skeleton::Points;
using unit::kPi;

constexpr double kRadius = 0.1;

/** Rings of 24 points, 0.02 apart, round the x axis from x = 0 to 4, none in the gap. */
Points
rodWithGap(double gap_from, double gap_to)
{
  Points q;
  for (int k = 0; k <= 200; ++k) {
    const double x = 0.02 * k;
    if (x > gap_from && x < gap_to)
      continue;
    for (int i = 0; i < 24; ++i) {
      const double phi = 2.0 * kPi * (i + 0.5 * (k % 2)) / 24.0;
      q.emplace_back(x, kRadius * std::cos(phi), kRadius * std::sin(phi));
    }
  }
  return q;
}

const Eigen::Vector3d kStart(0.0, 0.0, 0.0), kEnd(4.0, 0.0, 0.0);

TEST(InsideTest, ASegmentAlongTheRodIsInsideAndOneAcrossAGapIsNot)
{
  const Points whole = rodWithGap(5.0, 5.0), cut = rodWithGap(0.8, 1.2);
  const GridSearch whole_search(whole, kRadius), cut_search(cut, kRadius);
  EXPECT_TRUE(InsideTest(whole_search).segmentInside(kStart, kRadius, kEnd, kRadius));
  EXPECT_FALSE(InsideTest(cut_search).segmentInside(kStart, kRadius, kEnd, kRadius));
  // Either side of the gap alone stays in the data.
  EXPECT_TRUE(InsideTest(cut_search).segmentInside(kStart, kRadius, {0.7, 0, 0}, kRadius));
  EXPECT_TRUE(InsideTest(cut_search).segmentInside({1.3, 0, 0}, kRadius, kEnd, kRadius));
}

TEST(InsideTest, ARadiusNearZeroAtOneEndStillProbesTheWholeSegment)
{
  // The gap lies a quarter of the way along, away from the midpoint: a test that probed
  // the midpoint only would find the segment inside. A radius of 1e-300 at one end asks
  // for ~1e13 probes, beyond an int; they are capped, not overflowed.
  const Points cut = rodWithGap(0.8, 1.2);
  const GridSearch search(cut, kRadius);
  const InsideTest inside(search);
  for (const double tiny : {1e-300, 0.0, std::numeric_limits<double>::denorm_min()}) {
    EXPECT_FALSE(inside.segmentInside(kStart, tiny, kEnd, kRadius)) << tiny;
    EXPECT_FALSE(inside.segmentInside(kStart, kRadius, kEnd, tiny)) << tiny;
  }
  const Points whole = rodWithGap(5.0, 5.0);
  const GridSearch whole_search(whole, kRadius);
  EXPECT_TRUE(InsideTest(whole_search).segmentInside(kStart, 1e-300, kEnd, kRadius));
}

TEST(InsideTest, ASegmentNoLongerThanTheRadiusIsInside)
{
  const Points cut = rodWithGap(0.8, 1.2);
  const GridSearch search(cut, kRadius);
  // From one side of the gap to the other, but within the larger radius given.
  EXPECT_TRUE(InsideTest(search).segmentInside({0.75, 0, 0}, 0.5, {1.25, 0, 0}, 0.1));
  EXPECT_TRUE(InsideTest(search).segmentInside({0.75, 0, 0}, 0.0, {1.25, 0, 0}, 0.0));
}

} // namespace
