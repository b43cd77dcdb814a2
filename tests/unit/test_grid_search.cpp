/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * GridSearch against brute force: radius queries from far below the base cell to beyond
 * the cloud (every level of the grid pyramid), k-nearest queries, and the same answers
 * from several threads querying at once while the levels are built on first use.
 */
#include <pcl_l1skeleton/common/grid_search.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <limits>
#include <thread>
#include <vector>

namespace
{
using pcl::l1skeleton::GridSearch;
using pcl::l1skeleton::Points;
using unit::asSortedSet;
using unit::BruteForceSearch;
using unit::Random;

const std::vector<double> kRadii = {0.0, 1e-5, 1e-3, 0.01, 0.03, 0.1, 0.25, 0.6, 1.5, 4.0, 100.0};

TEST(GridSearch, RadiusAndKnnMatchBruteForce)
{
  for (const std::size_t n : {1u, 50u, 800u})
    for (const std::uint64_t seed : {1u, 2u, 3u})
      for (const double base : {0.002, 0.02, 0.5}) {
        const Points points = unit::boxCloud(n, 0.0, 1.0, seed);
        const GridSearch search(points, base);
        const BruteForceSearch brute(points);
        EXPECT_EQ(search.size(), n);
        Random rng(seed * 7);
        std::vector<int> si, bi;
        std::vector<double> sd, bd;
        for (int q = 0; q < 25; ++q) {
          const Eigen::Vector3d query = q % 3 == 0 ? points[rng.index(n)] : rng.inBox(-0.5, 1.5);
          for (const double r : kRadii) {
            search.radiusSearch(query, r, si, sd);
            brute.radiusSearch(query, r, bi, bd);
            ASSERT_EQ(asSortedSet(si, sd), asSortedSet(bi, bd)) << "n " << n << " radius " << r;
            ASSERT_EQ(search.radiusCount(query, r), bi.size()) << "n " << n << " radius " << r;
          }
          for (const int k : {1, 4, 17, static_cast<int>(n) + 1}) {
            search.nearestKSearch(query, k, si, sd);
            brute.nearestKSearch(query, k, bi, bd);
            ASSERT_EQ(si, bi) << "n " << n << " k " << k;
            ASSERT_EQ(sd, bd);
          }
        }
      }
}

TEST(GridSearch, BadBaseCellFallsBackAndStillMatches)
{
  const Points points = unit::boxCloud(200, -3.0, 3.0, 8);
  const BruteForceSearch brute(points);
  for (const double base : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    const GridSearch search(points, base);
    std::vector<int> si, bi;
    std::vector<double> sd, bd;
    for (const double r : kRadii) {
      search.radiusSearch({0.1, 0.2, 0.3}, r, si, sd);
      brute.radiusSearch({0.1, 0.2, 0.3}, r, bi, bd);
      EXPECT_EQ(asSortedSet(si, sd), asSortedSet(bi, bd)) << r;
    }
  }
}

TEST(GridSearch, ConcurrentQueriesGiveTheSequentialResults)
{
  const Points points = unit::boxCloud(1500, 0.0, 2.0, 77);
  Random rng(78);
  Points queries;
  for (int q = 0; q < 60; ++q)
    queries.push_back(rng.inBox(-0.2, 2.2));

  // The reference: brute force, one thread.
  const BruteForceSearch brute(points);
  using Answer = std::vector<std::pair<int, double>>;
  std::vector<Answer> expected;
  std::vector<std::vector<int>> expected_knn;
  std::vector<int> idx;
  std::vector<double> d2;
  for (const auto& q : queries) {
    for (const double r : kRadii) {
      brute.radiusSearch(q, r, idx, d2);
      expected.push_back(asSortedSet(idx, d2));
    }
    brute.nearestKSearch(q, 9, idx, d2);
    expected_knn.push_back(idx);
  }

  // A fresh search, so that the threads race to build the levels on first use; each
  // thread walks the queries from a different start.
  const GridSearch search(points, 0.01);
  constexpr int kThreads = 4;
  std::vector<std::vector<Answer>> got(kThreads, std::vector<Answer>(expected.size()));
  std::vector<std::vector<std::vector<int>>> got_knn(kThreads,
                                                     std::vector<std::vector<int>>(queries.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      std::vector<int> ti;
      std::vector<double> td;
      for (std::size_t s = 0; s < queries.size(); ++s) {
        const std::size_t q = (s + static_cast<std::size_t>(t) * 15) % queries.size();
        for (std::size_t r = 0; r < kRadii.size(); ++r) {
          search.radiusSearch(queries[q], kRadii[r], ti, td);
          got[static_cast<std::size_t>(t)][q * kRadii.size() + r] = asSortedSet(ti, td);
        }
        search.nearestKSearch(queries[q], 9, ti, td);
        got_knn[static_cast<std::size_t>(t)][q] = ti;
      }
    });
  for (auto& th : threads)
    th.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(got[static_cast<std::size_t>(t)], expected) << "thread " << t;
    EXPECT_EQ(got_knn[static_cast<std::size_t>(t)], expected_knn) << "thread " << t;
  }
}

} // namespace
