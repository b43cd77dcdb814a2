/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * linkedComponents against the obvious reference: a breadth-first search over all pairs
 * of points, on clouds of blobs and strands whose gaps lie near the link, with points
 * exactly a link apart, non-finite points, and a spread so wide that the cells grow.
 */
#include <pcl_l1skeleton/common/linked_components.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace
{
using pcl::l1skeleton::linkedComponents;
using pcl::l1skeleton::Points;

/** Per point the smallest index of its component, by breadth-first search over all pairs. */
std::vector<int>
bruteForceComponents(const Points& p, double link)
{
  std::vector<int> label(p.size(), -1);
  for (std::size_t s = 0; s < p.size(); ++s) {
    if (label[s] >= 0)
      continue;
    label[s] = static_cast<int>(s);
    if (!p[s].allFinite())
      continue;
    std::vector<std::size_t> stack{s};
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      for (std::size_t m = 0; m < p.size(); ++m)
        if (label[m] < 0 && p[m].allFinite() && (p[m] - p[k]).squaredNorm() <= link * link) {
          label[m] = static_cast<int>(s);
          stack.push_back(m);
        }
    }
  }
  return label;
}

/** Blobs and random walks (strands) in a box, so that components of every size occur. */
Points
blobsAndStrands(std::uint64_t seed, std::size_t n, double step)
{
  unit::Random rng(seed);
  Points p;
  while (p.size() < n) {
    Eigen::Vector3d x = rng.inBox(-1.0, 1.0);
    const bool strand = rng.uniform() < 0.5;
    const auto count = static_cast<std::size_t>(rng.uniform(1.0, 60.0));
    for (std::size_t k = 0; k < count && p.size() < n; ++k) {
      p.push_back(x);
      x += (strand ? step : 0.3 * step) * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    }
  }
  return p;
}

int
countComponents(const std::vector<int>& label)
{
  int c = 0;
  for (std::size_t i = 0; i < label.size(); ++i)
    c += label[i] == static_cast<int>(i) ? 1 : 0;
  return c;
}

TEST(LinkedComponents, MatchBruteForceOnBlobsAndStrands)
{
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Points p = blobsAndStrands(seed, 1500, 0.05);
    for (const double link : {0.01, 0.04, 0.07, 0.15, 0.5}) {
      const std::vector<int> want = bruteForceComponents(p, link);
      EXPECT_EQ(linkedComponents(p, link), want) << "seed " << seed << " link " << link;
    }
  }
  // The cases are not trivial: from many components to a few.
  const Points p = blobsAndStrands(1, 1500, 0.05);
  EXPECT_GT(countComponents(bruteForceComponents(p, 0.04)), 100);
  EXPECT_LT(countComponents(bruteForceComponents(p, 0.5)), 10);
}

TEST(LinkedComponents, PointsExactlyALinkApartAreLinked)
{
  // A chain along x with gaps of exactly 0.25 (exact in binary), then one gap just wider.
  Points p;
  for (int k = 0; k < 9; ++k)
    p.emplace_back(0.25 * k, 0.0, 0.0);
  p.emplace_back(2.0 + 0.25 + 1e-9, 0.0, 0.0);
  const std::vector<int> label = linkedComponents(p, 0.25);
  for (std::size_t k = 0; k < 9; ++k)
    EXPECT_EQ(label[k], 0) << k;
  EXPECT_EQ(label[9], 9);
  EXPECT_EQ(label, bruteForceComponents(p, 0.25));
}

TEST(LinkedComponents, NonFinitePointsStandAlone)
{
  Points p = blobsAndStrands(7, 400, 0.05);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  p[0] = Eigen::Vector3d(nan, 0.0, 0.0);
  p[17] = Eigen::Vector3d(0.0, inf, 0.0);
  p[200] = Eigen::Vector3d(0.0, 0.0, -inf);
  const std::vector<int> label = linkedComponents(p, 0.08);
  EXPECT_EQ(label, bruteForceComponents(p, 0.08));
  EXPECT_EQ(label[0], 0);
  EXPECT_EQ(label[17], 17);
  EXPECT_EQ(label[200], 200);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i != 0 && i != 17 && i != 200) {
      EXPECT_NE(label[i], 0) << i;
    }
  }
}

TEST(LinkedComponents, NoLinkLeavesEveryPointAlone)
{
  const Points p = blobsAndStrands(8, 200, 0.05);
  for (const double link : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity()}) {
    const std::vector<int> label = linkedComponents(p, link);
    ASSERT_EQ(label.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      EXPECT_EQ(label[i], static_cast<int>(i));
  }
  EXPECT_TRUE(linkedComponents(Points{}, 1.0).empty());
}

TEST(LinkedComponents, WideSpreadGrowsTheCellsAndStaysExact)
{
  // Blobs a link across, 1e12 links apart: more cells per axis than the grid allows, so
  // the cells grow far beyond the link and their points are compared one by one.
  Points p = blobsAndStrands(9, 300, 0.05);
  const Points far = blobsAndStrands(10, 300, 0.05);
  for (const auto& x : far)
    p.push_back(x + Eigen::Vector3d(1e10, 0.0, 0.0));
  for (const double link : {0.01, 0.07}) {
    const std::vector<int> want = bruteForceComponents(p, link);
    EXPECT_EQ(linkedComponents(p, link), want) << link;
    EXPECT_GT(countComponents(want), 20);
  }
}

} // namespace
