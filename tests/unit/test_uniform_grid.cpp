/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * UniformGrid against brute force: radius and k-nearest queries over several sizes, seeds
 * and cell sizes, in the dense layout and in the hashed one (far-apart clusters), with
 * NaN points, ties, the skip index, copies and views, and rebuilding.
 */
#include <pcl_l1skeleton/common/uniform_grid.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace
{
using pcl::l1skeleton::Points;
using pcl::l1skeleton::UniformGrid;
using unit::asSortedSet;
using unit::BruteForceSearch;
using unit::Random;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every radius query of a grid over points gives the brute-force set, distances included
// (both compute (p - q).squaredNorm(), so they agree exactly).
void
expectRadiusMatches(const UniformGrid& grid, const Points& points, const Points& queries,
                    const std::vector<double>& radii)
{
  const BruteForceSearch brute(points);
  std::vector<int> gi, bi;
  std::vector<double> gd, bd;
  for (const auto& q : queries)
    for (const double r : radii) {
      grid.radiusSearch(q, r, gi, gd);
      brute.radiusSearch(q, r, bi, bd);
      ASSERT_EQ(gi.size(), gd.size());
      ASSERT_EQ(asSortedSet(gi, gd), asSortedSet(bi, bd))
          << "query (" << q.transpose() << ") radius " << r;
      ASSERT_EQ(grid.radiusCount(q, r), bi.size()) << "query (" << q.transpose() << ") radius " << r;
    }
}

// Every kNN query (with and without skip) gives the brute-force list, in order: nearest
// first, ties by index.
void
expectKnnMatches(const UniformGrid& grid, const Points& points, const Points& queries,
                 const std::vector<int>& ks, Random& rng)
{
  const BruteForceSearch brute(points);
  std::vector<int> gi, bi;
  std::vector<double> gd, bd;
  for (const auto& q : queries)
    for (const int k : ks) {
      grid.nearestKSearch(q, k, gi, gd);
      brute.nearestK(q, k, -1, bi, bd);
      ASSERT_EQ(gi, bi) << "query (" << q.transpose() << ") k " << k;
      ASSERT_EQ(gd, bd);
      const int skip = static_cast<int>(rng.index(points.size()));
      grid.nearestKSearch(q, k, skip, gi, gd);
      brute.nearestK(q, k, skip, bi, bd);
      ASSERT_EQ(gi, bi) << "query (" << q.transpose() << ") k " << k << " skip " << skip;
      ASSERT_EQ(gd, bd);
    }
}

Points
queriesAround(const Points& points, double lo, double hi, std::size_t n, Random& rng)
{
  Points q;
  // Some queries exactly on points (distance 0), some anywhere, some outside the cloud.
  for (std::size_t i = 0; i < n / 3 && !points.empty(); ++i)
    q.push_back(points[rng.index(points.size())]);
  const double margin = 0.5 * (hi - lo);
  while (q.size() < n)
    q.push_back(rng.inBox(lo - margin, hi + margin));
  return q;
}

TEST(UniformGrid, DenseLayoutMatchesBruteForce)
{
  for (const std::size_t n : {1u, 7u, 100u, 700u})
    for (const std::uint64_t seed : {1u, 2u, 3u})
      for (const double cell : {0.04, 0.15, 3.0}) {
        const Points points = unit::boxCloud(n, 0.0, 1.0, seed);
        UniformGrid grid;
        grid.build(points, cell);
        EXPECT_EQ(grid.size(), n);
        Random rng(seed + 100);
        const Points queries = queriesAround(points, 0.0, 1.0, 30, rng);
        expectRadiusMatches(grid, points, queries, {0.0, 1e-3, 0.05, 0.2, cell, 0.7, 5.0});
        expectKnnMatches(grid, points, queries, {0, 1, 3, 10, static_cast<int>(n) + 5}, rng);
      }
}

TEST(UniformGrid, HashedLayoutMatchesBruteForce)
{
  // A few points in far-apart clusters with a small cell: the bounding box holds far more
  // cells than the dense layout allows, so the occupied cells are hashed.
  for (const std::uint64_t seed : {11u, 12u, 13u, 14u}) {
    Random rng(seed);
    Points points;
    const Eigen::Vector3d centres[] = {{0, 0, 0}, {1000, 0, 0}, {0, 700, -300}, {-500, 250, 900}};
    for (const auto& c : centres)
      for (int i = 0; i < 40; ++i)
        points.push_back(c + rng.inBox(-1.0, 1.0));
    UniformGrid grid;
    grid.build(points, 0.05);
    Points queries = queriesAround(points, -1.0, 1.0, 20, rng);
    for (const auto& c : centres)
      for (int i = 0; i < 5; ++i)
        queries.push_back(c + rng.inBox(-1.5, 1.5));
    // Far away from everything, between the clusters.
    queries.push_back({500, 350, 300});
    expectRadiusMatches(grid, points, queries, {0.0, 0.01, 0.05, 0.3, 1.0, 2.5});
    expectKnnMatches(grid, points, queries, {1, 5, 39, 41, 200}, rng);
  }
}

TEST(UniformGrid, HugeSpreadWithTinyCellStaysCorrect)
{
  // The cell grows to keep keys in range: queries must still find exactly the right points.
  Random rng(5);
  Points points;
  for (int i = 0; i < 30; ++i)
    points.push_back(rng.inBox(-1.0, 1.0));
  points.push_back({1e9, -1e9, 1e9});
  points.push_back({-1e9, 1e9, 0.0});
  UniformGrid grid;
  grid.build(points, 1e-6);
  const Points queries = queriesAround(points, -1.0, 1.0, 15, rng);
  expectRadiusMatches(grid, points, queries, {0.0, 1e-3, 0.5, 3.0});
  expectKnnMatches(grid, points, queries, {1, 4, 31, 32}, rng);
}

TEST(UniformGrid, RadiusCountTakesWholeCellsOnlyWhereAllTheirPointsCount)
{
  // A lattice of spacing 1/8 on the cell boundaries of cells 1/8 and 1/4 (all exact in
  // binary), queried at lattice points with radii a whole number of spacings: many points
  // lie exactly at the radius, on the faces of the cells that are counted whole.
  Points lattice;
  for (int i = 0; i < 17; ++i)
    for (int j = 0; j < 17; ++j)
      for (int k = 0; k < 17; ++k)
        lattice.emplace_back(0.125 * i, 0.125 * j, 0.125 * k);
  Random rng(21);
  Points queries;
  for (int q = 0; q < 12; ++q)
    queries.push_back(lattice[rng.index(lattice.size())]);
  for (const double cell : {0.125, 0.25, 0.1}) {
    UniformGrid grid;
    grid.build(lattice, cell);
    expectRadiusMatches(grid, lattice, queries, {0.125, 0.25, 0.5, 0.625, 1.0, 1.5});
  }
  // Far from the origin, where the rounding of a point's cell is largest against the cell,
  // and with radii of many cells, so that most of a ball is counted whole.
  for (const std::uint64_t seed : {22u, 23u}) {
    Points far = unit::boxCloud(4000, 0.0, 1.0, seed);
    for (auto& p : far)
      p += Eigen::Vector3d(3.0e6, -7.5e5, 1.0e6);
    Random qrng(seed);
    Points around;
    for (int q = 0; q < 10; ++q)
      around.push_back(far[qrng.index(far.size())]);
    UniformGrid grid;
    grid.build(far, 0.05);
    expectRadiusMatches(grid, far, around, {0.05, 0.2, 0.45});
    UniformGrid view; // no sorted copy: whole cells are counted through the index the same
    view.buildView(far, 0.05, false);
    expectRadiusMatches(view, far, around, {0.2, 0.45});
  }
}

TEST(UniformGrid, TiesAreBrokenByIndex)
{
  // A lattice queried at lattice points and cell centres: many neighbours at equal distance.
  Points points;
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 5; ++y)
      for (int z = 0; z < 5; ++z)
        points.emplace_back(x, y, z);
  // Duplicates too: the same position under several indices.
  points.emplace_back(2, 2, 2);
  points.emplace_back(2, 2, 2);
  Random rng(9);
  for (const double cell : {0.7, 1.0, 2.0}) {
    UniformGrid grid;
    grid.build(points, cell);
    const Points queries = {{2, 2, 2}, {0, 0, 0}, {1.5, 1.5, 1.5}, {4, 0, 2}, {2.5, 2, 2}};
    expectKnnMatches(grid, points, queries, {1, 2, 3, 6, 7, 8, 19, 27, 33}, rng);
    expectRadiusMatches(grid, points, queries, {0.0, 1.0, std::sqrt(2.0), std::sqrt(3.0)});
  }
}

TEST(UniformGrid, NaNPointsAreNeverReturned)
{
  Points points = unit::boxCloud(200, 0.0, 1.0, 21);
  std::vector<char> nan(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); i += 3) {
    points[i] = Eigen::Vector3d(kNaN, 0.5, 0.5);
    nan[i] = 1;
  }
  points[1] = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  nan[1] = 1;
  for (const double cell : {0.05, 0.3}) {
    UniformGrid grid;
    grid.build(points, cell);
    EXPECT_EQ(grid.size(), points.size()); // indices keep referring to the input
    std::vector<int> idx;
    std::vector<double> d2;
    grid.radiusSearch({0.5, 0.5, 0.5}, 100.0, idx, d2);
    EXPECT_EQ(idx.size(), 200u - 68u); // 67 multiples of 3 below 200, and index 1
    for (const int i : idx)
      EXPECT_FALSE(nan[static_cast<std::size_t>(i)]) << i;
    // k larger than the finite points: all finite points, none of the others.
    grid.nearestKSearch({0.5, 0.5, 0.5}, 1000, idx, d2);
    EXPECT_EQ(idx.size(), 200u - 68u);
    for (const int i : idx)
      EXPECT_FALSE(nan[static_cast<std::size_t>(i)]) << i;
    // Skipping a NaN point does not cost a neighbour.
    grid.nearestKSearch({0.5, 0.5, 0.5}, 1000, 0, idx, d2);
    EXPECT_EQ(idx.size(), 200u - 68u);
    Random rng(22);
    expectRadiusMatches(grid, points, queriesAround({}, 0.0, 1.0, 20, rng), {0.01, 0.1, 0.4});
    expectKnnMatches(grid, points, queriesAround({}, 0.0, 1.0, 20, rng), {1, 5, 50}, rng);
  }
}

TEST(UniformGrid, DegenerateInputsGiveEmptyResults)
{
  std::vector<int> idx{1, 2};
  std::vector<double> d2{1.0};
  UniformGrid unbuilt;
  unbuilt.radiusSearch({0, 0, 0}, 1.0, idx, d2);
  EXPECT_TRUE(idx.empty());
  EXPECT_TRUE(d2.empty());
  unbuilt.nearestKSearch({0, 0, 0}, 3, idx, d2);
  EXPECT_TRUE(idx.empty());
  EXPECT_EQ(unbuilt.size(), 0u);

  UniformGrid empty;
  empty.build({}, 0.1);
  empty.nearestKSearch({0, 0, 0}, 3, idx, d2);
  EXPECT_TRUE(idx.empty());

  const Points all_nan(5, Eigen::Vector3d::Constant(kNaN));
  UniformGrid nan_grid;
  nan_grid.build(all_nan, 0.1);
  nan_grid.radiusSearch({0, 0, 0}, 1e9, idx, d2);
  EXPECT_TRUE(idx.empty());
  nan_grid.nearestKSearch({0, 0, 0}, 3, idx, d2);
  EXPECT_TRUE(idx.empty());

  const Points points = unit::boxCloud(50, 0.0, 1.0, 3);
  UniformGrid grid;
  grid.build(points, 0.2);
  grid.radiusSearch(Eigen::Vector3d(kNaN, 0, 0), 1.0, idx, d2);
  EXPECT_TRUE(idx.empty());
  grid.radiusSearch({0.5, 0.5, 0.5}, -1.0, idx, d2);
  EXPECT_TRUE(idx.empty());
  grid.radiusSearch({0.5, 0.5, 0.5}, kNaN, idx, d2);
  EXPECT_TRUE(idx.empty());
  grid.nearestKSearch(Eigen::Vector3d(kNaN, 0, 0), 3, idx, d2);
  EXPECT_TRUE(idx.empty());
  grid.nearestKSearch({0.5, 0.5, 0.5}, -2, idx, d2);
  EXPECT_TRUE(idx.empty());
  // A bad cell size falls back to a valid one instead of failing.
  for (const double cell : {0.0, -1.0, kNaN}) {
    UniformGrid fallback;
    fallback.build(points, cell);
    EXPECT_GT(fallback.cellSize(), 0.0);
    Random rng(4);
    expectRadiusMatches(fallback, points, queriesAround(points, 0.0, 1.0, 10, rng), {0.1, 0.5});
  }
  // A single point, queried from far away.
  UniformGrid one;
  one.build({Eigen::Vector3d(3, 4, 5)}, 0.01);
  one.nearestKSearch({-100, 50, 7}, 2, idx, d2);
  ASSERT_EQ(idx.size(), 1u);
  EXPECT_EQ(idx[0], 0);
  one.nearestKSearch({-100, 50, 7}, 2, 0, idx, d2);
  EXPECT_TRUE(idx.empty());
}

TEST(UniformGrid, BuildCopiesAndBuildViewReferences)
{
  Points points = unit::boxCloud(300, 0.0, 1.0, 31);
  const Points original = points;
  UniformGrid copy, view;
  copy.build(points, 0.1);
  view.buildView(points, 0.1);
  Random rng(32);
  const Points queries = queriesAround(original, 0.0, 1.0, 20, rng);
  expectRadiusMatches(view, original, queries, {0.05, 0.2});
  expectKnnMatches(view, original, queries, {1, 8}, rng);
  // Changing the caller's points afterwards does not change the copy.
  for (auto& p : points)
    p += Eigen::Vector3d(10, 10, 10);
  expectRadiusMatches(copy, original, queries, {0.05, 0.2});
  expectKnnMatches(copy, original, queries, {1, 8}, rng);
}

TEST(UniformGrid, ViewWithoutSortedCopyMatchesBruteForce)
{
  // Dense and hashed layouts, NaN included: the same answers reading through the index.
  Points dense = unit::boxCloud(600, 0.0, 1.0, 61);
  dense[11] = Eigen::Vector3d(0.0, kNaN, 0.0);
  const Points sparse = {{0, 0, 0}, {700, 0, 0}, {0, 700, 0}, {1, 2, 3}, {0, 0, 700}};
  Random rng(62);
  UniformGrid grid;
  grid.buildView(dense, 0.08, false);
  expectRadiusMatches(grid, dense, queriesAround(dense, 0.0, 1.0, 30, rng), {0.0, 0.05, 0.3, 2.0});
  expectKnnMatches(grid, dense, queriesAround(dense, 0.0, 1.0, 15, rng), {1, 7, 50}, rng);
  grid.buildView(sparse, 0.5, false);
  expectRadiusMatches(grid, sparse, {{0, 0, 0}, {3, 3, 3}, {700, 1, 0}}, {1.0, 5.0, 1000.0});
  expectKnnMatches(grid, sparse, {{350, 350, 0}}, {1, 3, 5}, rng);
}

TEST(UniformGrid, RebuildForgetsThePreviousPoints)
{
  // Hashed first, then dense with other points, then hashed again: nothing stale remains.
  const Points sparse = {{0, 0, 0}, {500, 0, 0}, {0, 500, 0}, {0, 0, 500}};
  const Points dense = unit::boxCloud(400, 0.0, 1.0, 41);
  UniformGrid grid;
  Random rng(42);
  grid.build(sparse, 0.01);
  expectRadiusMatches(grid, sparse, {{0, 0, 0}, {500, 0, 0}}, {0.0, 1.0, 600.0});
  grid.build(dense, 0.1);
  EXPECT_EQ(grid.size(), dense.size());
  expectRadiusMatches(grid, dense, queriesAround(dense, 0.0, 1.0, 20, rng), {0.05, 0.3, 2.0});
  expectKnnMatches(grid, dense, queriesAround(dense, 0.0, 1.0, 10, rng), {1, 6}, rng);
  grid.build(sparse, 0.01);
  EXPECT_EQ(grid.size(), sparse.size());
  expectRadiusMatches(grid, sparse, {{0.5, 0.5, 0.5}, {0, 500, 0}}, {1.0, 1000.0});
  expectKnnMatches(grid, sparse, {{250, 250, 0}}, {1, 2, 4}, rng);
}

TEST(UniformGrid, RunsOnlyGivesTheSameRunsAndKeepsNoPoints)
{
  // Dense and hashed layouts, with a NaN point: the runs-only index has the cells, runs and
  // sorted indices of a full build, the bounding box of the finite points, and no points.
  Points dense = unit::boxCloud(500, -1.0, 2.0, 51);
  dense[7] = Eigen::Vector3d(kNaN, 0.0, 0.0);
  const Points sparse = {{0, 0, 0}, {900, 0, 0}, {0, 900, 0}, {3, 4, 5}, {0, 0, 900}};
  Random rng(52);
  for (const Points* points : {static_cast<const Points*>(&dense), &sparse}) {
    UniformGrid full, runs_only;
    full.build(*points, 0.25);
    {
      const Points temporary = *points; // gone before the queries: nothing may refer to it
      runs_only.buildRunsOnly(temporary, 0.25);
    }
    EXPECT_EQ(runs_only.sortedIndices(), full.sortedIndices());
    EXPECT_EQ(runs_only.size(), 0u);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const auto& p : *points)
      if (p.allFinite()) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    EXPECT_EQ(runs_only.boundsMin(), lo);
    EXPECT_EQ(runs_only.boundsMax(), hi);
    std::vector<UniformGrid::Run> a, b;
    std::vector<int> indices;
    std::vector<double> d2;
    for (const auto& q : queriesAround(*points, -1.0, 2.0, 30, rng))
      for (const double r : {0.1, 0.6, 5.0}) {
        full.radiusRuns(q, r, a);
        runs_only.radiusRuns(q, r, b);
        ASSERT_EQ(a, b) << "query (" << q.transpose() << ") radius " << r;
        runs_only.radiusSearch(q, r, indices, d2);
        EXPECT_TRUE(indices.empty());
        runs_only.nearestKSearch(q, 3, indices, d2);
        EXPECT_TRUE(indices.empty());
      }
  }
}

// The cell order that the per-point passes (density weights, surface contacts) walk.
TEST(UniformGrid, SortedIndicesVisitEachFinitePointOnceCellByCell)
{
  Points points = unit::boxCloud(800, 0.0, 1.0, 71);
  points[3] = Eigen::Vector3d(kNaN, kNaN, kNaN);
  const double cell = 0.2;
  UniformGrid grid;
  grid.buildRunsOnly(points, cell);
  const std::vector<int>& order = grid.sortedIndices();
  ASSERT_EQ(order.size(), points.size() - 1);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0, expected = 0; k < sorted.size(); ++k, ++expected) {
    if (expected == 3)
      ++expected; // the NaN point is left out
    ASSERT_EQ(sorted[k], static_cast<int>(expected));
  }
  // Each cell's points are contiguous in the order: a cell, once left, never comes back.
  // Cells are counted from the lower corner of the finite points' box.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  for (const auto& p : points)
    if (p.allFinite())
      lo = lo.cwiseMin(p);
  const auto cellOf = [&](int i) {
    const Eigen::Vector3d p = points[static_cast<std::size_t>(i)] - lo;
    return std::array<int, 3>{static_cast<int>(p.x() / cell), static_cast<int>(p.y() / cell),
                              static_cast<int>(p.z() / cell)};
  };
  std::vector<std::array<int, 3>> left;
  for (std::size_t k = 1; k < order.size(); ++k)
    if (cellOf(order[k]) != cellOf(order[k - 1])) {
      left.push_back(cellOf(order[k - 1]));
      EXPECT_EQ(std::find(left.begin(), left.end(), cellOf(order[k])), left.end());
    }
}

} // namespace
