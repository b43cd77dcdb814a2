/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * SegmentGrid and pointSegmentSqrDistance against a brute-force scan.
 */
#include <pcl_l1skeleton/evaluation/segment_grid.h>

#include <Eigen/Geometry> // cross()

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using pcl::l1skeleton::evaluation::pointSegmentSqrDistance;
using pcl::l1skeleton::evaluation::SegmentGrid;

namespace
{
/** Uniform in [-1, 1) from the raw 64-bit output, identical on every standard library. */
double
uniform(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * 0x1.0p-52 - 1.0;
}

Eigen::Vector3d
randomPoint(std::mt19937_64& rng, double scale)
{
  return scale * Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
}

/** Distance by cases (before a, after b, beside), not by the clamped projection. */
double
referenceDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d d = b - a;
  if (d.squaredNorm() == 0.0 || (p - a).dot(d) <= 0.0)
    return (p - a).norm();
  if ((p - b).dot(d) >= 0.0)
    return (p - b).norm();
  return d.cross(p - a).norm() / d.norm();
}

double
bruteForceDistance(const std::vector<Eigen::Vector3d>& starts,
                   const std::vector<Eigen::Vector3d>& ends,
                   const Eigen::Vector3d& p)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < starts.size(); ++i)
    if (starts[i].allFinite() && ends[i].allFinite())
      best = std::min(best, referenceDistance(p, starts[i], ends[i]));
  return best;
}
} // namespace

TEST(PointSegmentDistance, KnownCases)
{
  const Eigen::Vector3d a(0, 0, 0), b(10, 0, 0);
  double t = -1.0;
  EXPECT_DOUBLE_EQ(pointSegmentSqrDistance(Eigen::Vector3d(4, 3, 0), a, b, t), 9.0);
  EXPECT_DOUBLE_EQ(t, 0.4);
  EXPECT_DOUBLE_EQ(pointSegmentSqrDistance(Eigen::Vector3d(13, 4, 0), a, b, t), 25.0);
  EXPECT_DOUBLE_EQ(t, 1.0);
  EXPECT_DOUBLE_EQ(pointSegmentSqrDistance(Eigen::Vector3d(-1, 0, 1), a, b, t), 2.0);
  EXPECT_DOUBLE_EQ(t, 0.0);
  // Degenerate segment: a point.
  EXPECT_DOUBLE_EQ(pointSegmentSqrDistance(Eigen::Vector3d(1, 2, 2), a, a, t), 9.0);
  EXPECT_DOUBLE_EQ(t, 0.0);
}

TEST(SegmentGrid, EmptyAndNonFinite)
{
  SegmentGrid grid;
  EXPECT_EQ(grid.nearest(Eigen::Vector3d::Zero()).segment, -1);
  grid.build({}, {});
  EXPECT_EQ(grid.nearest(Eigen::Vector3d::Zero()).segment, -1);
  EXPECT_TRUE(std::isinf(grid.nearest(Eigen::Vector3d::Zero()).sqr_distance));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  grid.build({Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(5, 5, 5)},
             {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(6, 5, 5)});
  ASSERT_EQ(grid.size(), 2u);
  const SegmentGrid::Hit hit = grid.nearest(Eigen::Vector3d(0.5, 0, 0));
  EXPECT_EQ(hit.segment, 1); // the non-finite segment 0 is never returned
  EXPECT_NEAR(hit.sqr_distance, 4.5 * 4.5 + 50.0, 1e-9);
  EXPECT_EQ(grid.nearest(Eigen::Vector3d(nan, 0, 0)).segment, -1);
}

TEST(SegmentGrid, TiesGoToTheLowestIndex)
{
  SegmentGrid grid;
  // Segments 0 and 2 are the same; 1 is as far from the query as they are.
  grid.build({Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0)},
             {Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, -1, 0), Eigen::Vector3d(1, 1, 0)});
  const SegmentGrid::Hit hit = grid.nearest(Eigen::Vector3d(0.5, 0, 0));
  EXPECT_EQ(hit.segment, 0);
  EXPECT_DOUBLE_EQ(hit.t, 0.5);
}

// Sets of segments unlike each other: short ones, long ones across the box, points, a far
// cluster that makes the box mostly empty; queries inside, around and very far.
TEST(SegmentGrid, MatchesBruteForce)
{
  std::mt19937_64 rng(7);
  for (const int num_segments : {1, 2, 17, 300, 2000}) {
    for (int layout = 0; layout < 4; ++layout) {
      std::vector<Eigen::Vector3d> starts, ends;
      for (int i = 0; i < num_segments; ++i) {
        const Eigen::Vector3d a = randomPoint(rng, 10.0);
        Eigen::Vector3d b;
        switch (layout) {
        case 0: b = a + randomPoint(rng, 0.3); break;   // short
        case 1: b = randomPoint(rng, 10.0); break;      // long, across the box
        case 2: b = i % 3 == 0 ? a : a + randomPoint(rng, 1.0); break; // some points
        default: // a flat set with a far cluster
          b = a + randomPoint(rng, 0.5);
          b.z() = 0.0;
          if (i % 50 == 0)
            b += Eigen::Vector3d(1e4, 0, 0);
          break;
        }
        starts.push_back(a);
        ends.push_back(b);
      }
      SegmentGrid grid;
      grid.build(starts, ends);
      for (int q = 0; q < 300; ++q) {
        Eigen::Vector3d p = randomPoint(rng, q % 10 == 0 ? 100.0 : 12.0);
        if (q % 37 == 0)
          p = Eigen::Vector3d(1e20, -3e19, 5.0); // far outside: clamped cell coordinates
        if (q % 41 == 0)
          p = starts[static_cast<std::size_t>(q) % starts.size()]; // on a segment
        const SegmentGrid::Hit hit = grid.nearest(p);
        const double expected = bruteForceDistance(starts, ends, p);
        ASSERT_GE(hit.segment, 0);
        EXPECT_NEAR(std::sqrt(hit.sqr_distance), expected, 1e-9 * (1.0 + expected))
            << "segments " << num_segments << " layout " << layout << " query " << q;
        // The hit's own segment and parameter give the distance it reports.
        const Eigen::Vector3d& a = starts[static_cast<std::size_t>(hit.segment)];
        const Eigen::Vector3d& b = ends[static_cast<std::size_t>(hit.segment)];
        EXPECT_NEAR((a + hit.t * (b - a) - p).norm(), expected, 1e-9 * (1.0 + expected));
      }
    }
  }
}

// within(): exactly the segments a brute-force scan finds within the radius (each once,
// by increasing index), over the same kinds of sets, with radii from 0 to beyond the box.
TEST(SegmentGrid, WithinMatchesBruteForce)
{
  std::mt19937_64 rng(8);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const int num_segments : {1, 17, 300, 2000}) {
    for (int layout = 0; layout < 3; ++layout) {
      std::vector<Eigen::Vector3d> starts, ends;
      for (int i = 0; i < num_segments; ++i) {
        const Eigen::Vector3d a = randomPoint(rng, 10.0);
        const Eigen::Vector3d b = layout == 0   ? Eigen::Vector3d(a + randomPoint(rng, 0.3))
                                  : layout == 1 ? randomPoint(rng, 10.0)
                                                : (i % 3 == 0 ? a : Eigen::Vector3d(a + randomPoint(rng, 1.0)));
        starts.push_back(a);
        ends.push_back(i % 97 == 5 ? Eigen::Vector3d(nan, 0, 0) : b); // never returned
      }
      SegmentGrid grid;
      grid.build(starts, ends);
      std::vector<SegmentGrid::Hit> hits;
      for (int q = 0; q < 100; ++q) {
        const Eigen::Vector3d p = q % 17 == 0 ? starts[static_cast<std::size_t>(q) % starts.size()]
                                              : randomPoint(rng, 14.0);
        const double radius = q % 11 == 0 ? 0.0 : q % 13 == 0 ? 50.0 : 0.2 + 2.0 * std::abs(uniform(rng));
        grid.within(p, radius, hits);
        std::vector<int> expected;
        for (std::size_t i = 0; i < starts.size(); ++i)
          if (starts[i].allFinite() && ends[i].allFinite() &&
              referenceDistance(p, starts[i], ends[i]) <= radius * (1.0 + 1e-12))
            expected.push_back(static_cast<int>(i));
        std::vector<int> found;
        for (const SegmentGrid::Hit& hit : hits) {
          found.push_back(hit.segment);
          const Eigen::Vector3d& a = starts[static_cast<std::size_t>(hit.segment)];
          const Eigen::Vector3d& b = ends[static_cast<std::size_t>(hit.segment)];
          EXPECT_NEAR((a + hit.t * (b - a) - p).squaredNorm(), hit.sqr_distance, 1e-9);
        }
        // Borderline distances (within rounding of the radius) may go either way.
        std::vector<int> strict;
        for (const int i : expected)
          if (referenceDistance(p, starts[static_cast<std::size_t>(i)], ends[static_cast<std::size_t>(i)]) <=
              radius * (1.0 - 1e-12))
            strict.push_back(i);
        EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));
        EXPECT_TRUE(std::adjacent_find(found.begin(), found.end()) == found.end());
        EXPECT_TRUE(std::includes(expected.begin(), expected.end(), found.begin(), found.end()))
            << "segments " << num_segments << " layout " << layout << " query " << q;
        EXPECT_TRUE(std::includes(found.begin(), found.end(), strict.begin(), strict.end()))
            << "segments " << num_segments << " layout " << layout << " query " << q;
      }
    }
  }
  // Nothing for a query or radius that is not finite, or a query far outside.
  SegmentGrid grid;
  grid.build({Eigen::Vector3d::Zero()}, {Eigen::Vector3d(1, 0, 0)});
  std::vector<SegmentGrid::Hit> hits;
  grid.within(Eigen::Vector3d(nan, 0, 0), 1.0, hits);
  EXPECT_TRUE(hits.empty());
  grid.within(Eigen::Vector3d::Zero(), std::numeric_limits<double>::infinity(), hits);
  EXPECT_TRUE(hits.empty());
  grid.within(Eigen::Vector3d(1e30, 0, 0), 5.0, hits);
  EXPECT_TRUE(hits.empty());
  grid.within(Eigen::Vector3d(0.5, 0.5, 0), 0.5, hits);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_DOUBLE_EQ(hits[0].t, 0.5);
}
