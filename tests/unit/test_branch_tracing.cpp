/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Branch candidates and tracing (Section 4.2): sigma smoothing against a brute-force kNN
 * average; tracing on a straight line, a line with a sharp turn, short traces, candidates
 * absorbed beside a branch, ties and independence of the search order; the distance to a
 * polyline against dense sampling of its segments.
 */
#include <pcl_l1skeleton/branches/branch_candidates.h>
#include <pcl_l1skeleton/branches/branch_tracing.h>
#include <pcl_l1skeleton/common/uniform_grid.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>
#include <vector>

namespace
{
using pcl::l1skeleton::distanceToPolyline;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::smoothSigma;
using pcl::l1skeleton::traceBranches;
using pcl::l1skeleton::TracingInput;
using pcl::l1skeleton::TracingResult;
using pcl::l1skeleton::UniformGrid;
using unit::BruteForceSearch;
using unit::Random;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(SmoothSigma, MatchesBruteForceKnnAverage)
{
  for (const std::uint64_t seed : {1u, 2u, 3u})
    for (const std::size_t n : {1u, 6u, 80u, 400u})
      for (const int k : {1, 5, 9}) {
        Random rng(seed);
        const Points positions = unit::boxCloud(n, 0.0, 1.0, seed);
        std::vector<double> sigma;
        std::vector<int> members;
        Points grid_points(n, Eigen::Vector3d::Constant(kNaN));
        for (std::size_t i = 0; i < n; ++i) {
          sigma.push_back(rng.uniform(1.0 / 3.0, 1.0));
          if (rng.index(4) != 0) { // three in four are members
            members.push_back(static_cast<int>(i));
            grid_points[i] = positions[i];
          }
        }
        UniformGrid grid;
        grid.build(grid_points, 0.1);
        const std::vector<double> got = smoothSigma(sigma, members, positions, grid, k);
        ASSERT_EQ(got.size(), sigma.size());
        // Above 256 members the loop runs in parallel: any thread count, the same values.
        for (const int threads : {1, 2, 3})
          EXPECT_EQ(smoothSigma(sigma, members, positions, grid, k, threads), got) << threads;
        // Brute force over the members only, the sample itself included.
        const BruteForceSearch brute(grid_points);
        std::vector<char> is_member(n, 0);
        std::vector<int> idx;
        std::vector<double> d2;
        for (const int i : members) {
          is_member[static_cast<std::size_t>(i)] = 1;
          brute.nearestKSearch(positions[static_cast<std::size_t>(i)], k, idx, d2);
          ASSERT_FALSE(idx.empty());
          EXPECT_EQ(idx[0], i); // its own nearest
          double sum = 0.0;
          for (const int j : idx)
            sum += sigma[static_cast<std::size_t>(j)];
          EXPECT_DOUBLE_EQ(got[static_cast<std::size_t>(i)], sum / static_cast<double>(idx.size()));
        }
        for (std::size_t i = 0; i < n; ++i)
          if (!is_member[i]) {
            EXPECT_EQ(got[i], sigma[i]) << "non-members keep their value";
          }
      }
}

TEST(SmoothSigma, IsolatedOutlierIsSmoothedAway)
{
  // A lone high sigma among low ones drops to the average of its K nearest.
  Points p;
  std::vector<double> sigma;
  std::vector<int> members;
  for (int i = 0; i < 10; ++i) {
    p.emplace_back(0.1 * i, 0, 0);
    sigma.push_back(i == 4 ? 1.0 : 0.4);
    members.push_back(i);
  }
  UniformGrid grid;
  grid.build(p, 0.2);
  const std::vector<double> s = smoothSigma(sigma, members, p, grid, 5);
  EXPECT_NEAR(s[4], (1.0 + 4 * 0.4) / 5.0, 1e-15);
  EXPECT_NEAR(s[9], 0.4, 1e-15);
}

// Reports the neighbours of a brute-force search in reverse order: tracing must not depend
// on the order in which a search lists them.
class ReversedSearch : public BruteForceSearch
{
public:
  using BruteForceSearch::BruteForceSearch;

  void
  radiusSearch(const Eigen::Vector3d& query,
               double radius,
               std::vector<int>& indices,
               std::vector<double>& sqr_distances) const override
  {
    BruteForceSearch::radiusSearch(query, radius, indices, sqr_distances);
    std::reverse(indices.begin(), indices.end());
    std::reverse(sqr_distances.begin(), sqr_distances.end());
  }
};

struct Tracing
{
  Points x;
  std::vector<char> candidate;
  std::vector<double> sigma;
  Points direction;

  void
  add(const Eigen::Vector3d& p, double s, const Eigen::Vector3d& dir, bool is_candidate = true)
  {
    x.push_back(p);
    sigma.push_back(s);
    direction.push_back(dir);
    candidate.push_back(is_candidate ? 1 : 0);
  }

  TracingResult
  run(double radius, int min_size, double absorb_radius, bool reversed = false) const
  {
    const BruteForceSearch brute(x);
    const ReversedSearch rev(x);
    TracingInput in;
    in.positions = &x;
    in.candidate = &candidate;
    in.sigma = &sigma;
    in.direction = &direction;
    in.search = reversed ? static_cast<const pcl::l1skeleton::NeighborSearch*>(&rev) : &brute;
    in.radius = radius;
    in.max_cosine = -0.9;
    in.min_size = min_size;
    in.absorb_radius = absorb_radius;
    return traceBranches(in);
  }
};

// True when the chain visits its samples monotonically along axis.
bool
monotoneAlong(const Points& x, const std::vector<int>& chain, const Eigen::Vector3d& axis)
{
  bool up = true, down = true;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const double step = (x[static_cast<std::size_t>(chain[k])] - x[static_cast<std::size_t>(chain[k - 1])]).dot(axis);
    up = up && step > 0.0;
    down = down && step < 0.0;
  }
  return up || down;
}

TEST(BranchTracing, StraightLineGivesOneBranchInOrder)
{
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    Random rng(seed);
    const Eigen::Vector3d axis = rng.onSphere();
    // Samples along the line in shuffled index order, with slightly uneven spacing.
    std::vector<double> ts;
    for (int i = 0; i < 20; ++i)
      ts.push_back(0.1 * i + 0.02 * rng.uniform());
    for (std::size_t i = ts.size(); i > 1; --i)
      std::swap(ts[i - 1], ts[rng.index(i)]);
    Tracing t;
    for (const double v : ts)
      t.add(v * axis, rng.uniform(0.9, 1.0), rng.uniform() < 0.5 ? axis : Eigen::Vector3d(-axis));
    for (const bool reversed : {false, true}) {
      const TracingResult r = t.run(0.25, 5, 0.05, reversed);
      ASSERT_EQ(r.branches.size(), 1u);
      EXPECT_EQ(r.branches[0].size(), 20u);
      EXPECT_TRUE(monotoneAlong(t.x, r.branches[0], axis));
      EXPECT_TRUE(r.rejected.empty());
      ASSERT_EQ(r.absorbed.size(), 1u);
      EXPECT_TRUE(r.absorbed[0].empty());
    }
  }
}

TEST(BranchTracing, SharpTurnSplitsIntoTwoBranches)
{
  Tracing t;
  for (int i = 0; i <= 10; ++i) // along x to the corner (1, 0, 0)
    t.add({0.1 * i, 0, 0}, i == 5 ? 0.99 : 0.95, Eigen::Vector3d::UnitX());
  for (int i = 1; i <= 10; ++i) // then along y
    t.add({1.0, 0.1 * i, 0}, i == 5 ? 0.98 : 0.95, Eigen::Vector3d::UnitY());
  const TracingResult r = t.run(0.25, 5, 0.0);
  ASSERT_EQ(r.branches.size(), 2u);
  std::set<int> seen;
  for (const auto& chain : r.branches) {
    for (const int c : chain)
      EXPECT_TRUE(seen.insert(c).second) << "sample " << c << " in two branches";
    // Each branch is straight: all on the x arm or all on the y arm (the corner counts as both).
    bool on_x = true, on_y = true;
    for (const int c : chain) {
      on_x = on_x && t.x[static_cast<std::size_t>(c)].y() == 0.0;
      on_y = on_y && t.x[static_cast<std::size_t>(c)].x() == 1.0;
    }
    EXPECT_TRUE(on_x || on_y);
  }
  EXPECT_EQ(seen.size(), t.x.size());
  // The first branch grows from the highest sigma, on the x arm, and takes the corner.
  EXPECT_TRUE(monotoneAlong(t.x, r.branches[0], Eigen::Vector3d::UnitX()));
  EXPECT_EQ(r.branches[0].size(), 11u);
  EXPECT_TRUE(monotoneAlong(t.x, r.branches[1], Eigen::Vector3d::UnitY()));
  EXPECT_EQ(r.branches[1].size(), 10u);
}

TEST(BranchTracing, ShortTracesAreRejected)
{
  Tracing t;
  for (int i = 0; i < 3; ++i) // too short
    t.add({0.1 * i, 0, 0}, 0.95, Eigen::Vector3d::UnitX());
  for (int i = 0; i < 5; ++i) // exactly min_size, far away
    t.add({0.1 * i, 5, 0}, 0.95, Eigen::Vector3d::UnitX());
  t.add({3, 3, 3}, 0.99, Eigen::Vector3d::UnitZ()); // alone
  t.add({0.1, 0.05, 0}, 0.2, Eigen::Vector3d::UnitX(), false); // not a candidate
  const TracingResult r = t.run(0.25, 5, 0.0);
  ASSERT_EQ(r.branches.size(), 1u);
  EXPECT_EQ(r.branches[0].size(), 5u);
  for (const int c : r.branches[0])
    EXPECT_EQ(t.x[static_cast<std::size_t>(c)].y(), 5.0);
  EXPECT_EQ(r.rejected, (std::vector<int>{0, 1, 2, 8}));
  // With min_size 6 nothing is a branch and every candidate is rejected.
  const TracingResult none = t.run(0.25, 6, 0.0);
  EXPECT_TRUE(none.branches.empty());
  EXPECT_EQ(none.rejected, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(BranchTracing, CandidatesBesideTheBranchAreAbsorbed)
{
  Tracing t;
  for (int i = 0; i < 10; ++i)
    t.add({0.1 * i, 0, 0}, 0.97, Eigen::Vector3d::UnitX());
  // Between the line's samples and 0.04 off it: too far off the straight line to be
  // followed (cos > -0.9), close enough to be absorbed.
  t.add({0.25, 0.04, 0}, 0.92, Eigen::Vector3d::UnitX());   // 10
  t.add({0.55, 0, -0.04}, 0.92, Eigen::Vector3d::UnitX());  // 11
  t.add({0.45, 0.3, 0}, 0.92, Eigen::Vector3d::UnitX());    // 12: too far to be absorbed
  t.add({0.65, 0.03, 0}, 0.2, Eigen::Vector3d::UnitX(), false); // 13: not a candidate
  const TracingResult r = t.run(0.25, 5, 0.05);
  ASSERT_EQ(r.branches.size(), 1u);
  EXPECT_EQ(r.branches[0].size(), 10u);
  EXPECT_EQ(r.absorbed[0], (std::vector<int>{10, 11}));
  for (const int a : r.absorbed[0])
    EXPECT_LE(distanceToPolyline(t.x[static_cast<std::size_t>(a)], t.x, r.branches[0]), 0.05);
  EXPECT_EQ(r.rejected, (std::vector<int>{12}));
  // Without absorption they stay candidates and form rejected traces of their own.
  const TracingResult kept = t.run(0.25, 5, 0.0);
  EXPECT_TRUE(kept.absorbed[0].empty());
  EXPECT_EQ(kept.rejected, (std::vector<int>{10, 11, 12}));
}

TEST(BranchTracing, TiesAreBrokenByIndex)
{
  // From the seed at the origin two candidates lie ahead at exactly the same distance:
  // the lower index is taken, whichever order the search reports them in.
  for (const bool swap : {false, true})
    for (const bool reversed : {false, true}) {
      Tracing t;
      t.add({0, 0, 0}, 0.99, Eigen::Vector3d::UnitX());
      const Eigen::Vector3d a(0.1, 0.01, 0), b(0.1, -0.01, 0);
      t.add(swap ? b : a, 0.95, Eigen::Vector3d::UnitX());
      t.add(swap ? a : b, 0.95, Eigen::Vector3d::UnitX());
      for (int i = 2; i < 6; ++i)
        t.add({0.1 * i, 0, 0}, 0.95, Eigen::Vector3d::UnitX());
      const TracingResult r = t.run(0.25, 3, 0.0, reversed);
      ASSERT_FALSE(r.branches.empty());
      const auto& chain = r.branches[0];
      EXPECT_NE(std::find(chain.begin(), chain.end(), 1), chain.end());
      EXPECT_EQ(std::find(chain.begin(), chain.end(), 2), chain.end());
    }
  // Equal sigma: the lower index seeds first, and the result is the same every time.
  Tracing t;
  Random rng(3);
  for (int line = 0; line < 3; ++line)
    for (int i = 0; i < 8; ++i)
      t.add({0.1 * i + 0.01 * rng.uniform(), 0.5 * line, 0.01 * rng.uniform()}, 0.95,
            Eigen::Vector3d::UnitX());
  t.add(t.x[3], 0.95, Eigen::Vector3d::UnitX()); // a duplicate position
  const TracingResult first = t.run(0.25, 5, 0.02);
  const TracingResult again = t.run(0.25, 5, 0.02, true);
  EXPECT_EQ(first.branches, again.branches);
  EXPECT_EQ(first.absorbed, again.absorbed);
  EXPECT_EQ(first.rejected, again.rejected);
  ASSERT_EQ(first.branches.size(), 3u);
  // The first seed is the lowest index of the equal sigmas.
  EXPECT_NE(std::find(first.branches[0].begin(), first.branches[0].end(), 0), first.branches[0].end());
  // The duplicate of sample 3 lies on the first branch: absorbed, never traced.
  EXPECT_EQ(first.absorbed[0], (std::vector<int>{24}));
}

TEST(BranchTracing, SearchOrderDoesNotMatterOnRandomInput)
{
  for (const std::uint64_t seed : {5u, 6u, 7u, 8u}) {
    Random rng(seed);
    Tracing t;
    for (int i = 0; i < 120; ++i) {
      const Eigen::Vector3d p = rng.inBox(0.0, 1.0);
      t.add(p, rng.uniform(0.5, 1.0), rng.onSphere(), rng.index(5) != 0);
    }
    const TracingResult a = t.run(0.3, 3, 0.05, false);
    const TracingResult b = t.run(0.3, 3, 0.05, true);
    EXPECT_EQ(a.branches, b.branches);
    EXPECT_EQ(a.absorbed, b.absorbed);
    EXPECT_EQ(a.rejected, b.rejected);
    // Every candidate ends in exactly one place.
    std::vector<int> all;
    for (const auto& c : a.branches)
      all.insert(all.end(), c.begin(), c.end());
    for (const auto& c : a.absorbed)
      all.insert(all.end(), c.begin(), c.end());
    all.insert(all.end(), a.rejected.begin(), a.rejected.end());
    std::sort(all.begin(), all.end());
    std::vector<int> expected;
    for (std::size_t i = 0; i < t.x.size(); ++i)
      if (t.candidate[i])
        expected.push_back(static_cast<int>(i));
    EXPECT_EQ(all, expected);
  }
}

TEST(DistanceToPolyline, MatchesDenseSampling)
{
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    Random rng(seed);
    Points x;
    for (int i = 0; i < 8; ++i)
      x.push_back(rng.inBox(-1.0, 1.0));
    x.push_back(x[3]); // a zero-length segment
    const std::vector<int> chain = {0, 5, 2, 3, 8, 7, 1};
    constexpr int kSteps = 4000;
    for (int q = 0; q < 20; ++q) {
      const Eigen::Vector3d p = rng.inBox(-1.5, 1.5);
      double sampled = std::numeric_limits<double>::infinity();
      double max_step = 0.0;
      for (std::size_t k = 1; k < chain.size(); ++k) {
        const Eigen::Vector3d& a = x[static_cast<std::size_t>(chain[k - 1])];
        const Eigen::Vector3d& b = x[static_cast<std::size_t>(chain[k])];
        max_step = std::max(max_step, (b - a).norm() / kSteps);
        for (int s = 0; s <= kSteps; ++s)
          sampled = std::min(sampled, (a + (b - a) * (static_cast<double>(s) / kSteps) - p).norm());
      }
      const double d = distanceToPolyline(p, x, chain);
      EXPECT_LE(d, sampled + 1e-12);
      EXPECT_GE(d, sampled - 0.5 * max_step - 1e-12);
    }
  }
  const Points x = {{1, 2, 3}};
  EXPECT_DOUBLE_EQ(distanceToPolyline({1, 2, 5}, x, {0}), 2.0);
  EXPECT_EQ(distanceToPolyline({1, 2, 5}, x, {}), std::numeric_limits<double>::infinity());
}

} // namespace
