/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Contraction at one radius (Section 4.1): frozen branch samples never move, removed
 * samples take no part, the result does not depend on the thread count, the iteration
 * count and callback agree, and samples on a noisy cylinder move towards its axis.
 */
#include <pcl_l1skeleton/contraction/contraction_stage.h>
#include <pcl_l1skeleton/contraction/contraction_step.h>
#include <pcl_l1skeleton/contraction/directionality.h>
#include <pcl_l1skeleton/contraction/sample_thinning.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
using pcl::SampleLabel;
using pcl::l1skeleton::contractAtRadius;
using pcl::l1skeleton::kThinningTarget;
using pcl::l1skeleton::Parameters;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::SampleState;
using unit::Random;

// Points on the surface of a cylinder of the given radius around the z axis, z in [0, length],
// with Gaussian radial noise.
Points
noisyCylinder(std::size_t n, double radius, double length, double noise, std::uint64_t seed)
{
  Random rng(seed);
  Points p;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * unit::kPi * rng.uniform();
    const double r = radius + noise * rng.normal();
    p.emplace_back(r * std::cos(a), r * std::sin(a), rng.uniform(0.0, length));
  }
  return p;
}

double
meanAxisDistance(const SampleState& s, double z_lo, double z_hi)
{
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.isMoving(i) && s.x[i].z() > z_lo && s.x[i].z() < z_hi) {
      sum += s.x[i].head<2>().norm();
      ++count;
    }
  return count > 0 ? sum / count : 0.0;
}

Points
everyKth(const Points& p, std::size_t k)
{
  Points out;
  for (std::size_t i = 0; i < p.size(); i += k)
    out.push_back(p[i]);
  return out;
}

struct Fixture
{
  Points q;
  std::vector<double> weights;
  Parameters params;
};

Fixture
cylinderFixture(std::uint64_t seed)
{
  Fixture f;
  f.q = noisyCylinder(2500, 1.0, 6.0, 0.02, seed);
  f.weights.assign(f.q.size(), 1.0 / 20.0);
  f.params.max_iterations_per_stage = 8;
  f.params.threads = 1;
  return f;
}

// Dense enough for the thinning of crowded samples: twice kThinningTarget within h = 3 of
// most points.
Fixture
crowdedCylinderFixture(std::uint64_t seed)
{
  Fixture f = cylinderFixture(seed);
  f.q = noisyCylinder(6000, 1.0, 6.0, 0.02, seed);
  f.weights.assign(f.q.size(), 1.0 / 20.0);
  return f;
}

// Eq. (4) for sample i from the given iterate, in double precision over brute-force
// neighbourhoods: the input points within h, and the other samples within h that are not
// removed, with sigma from Eq. (2); over-relaxed by f.params.relaxation (omega): the iterate
// is x + omega (T(x) - x), with T(x) the right-hand side of Eq. (4). sample_neighbors, if
// given, receives how many samples.
Eigen::Vector3d
referenceStep(const Fixture& f, const SampleState& at, std::size_t i, double h,
              std::size_t* sample_neighbors = nullptr)
{
  const Eigen::Vector3d& x = at.x[i];
  std::vector<int> qi, si;
  std::vector<double> qd;
  for (std::size_t j = 0; j < f.q.size(); ++j)
    if ((f.q[j] - x).squaredNorm() <= h * h) {
      qi.push_back(static_cast<int>(j));
      qd.push_back((f.q[j] - x).squaredNorm());
    }
  for (std::size_t k = 0; k < at.size(); ++k)
    if (k != i && !at.isRemoved(k) && (at.x[k] - x).squaredNorm() <= h * h)
      si.push_back(static_cast<int>(k));
  if (sample_neighbors)
    *sample_neighbors = si.size();
  const double sigma = pcl::l1skeleton::computeDirectionality(x, at.x, si, h).sigma;
  const Eigen::Vector3d t = pcl::l1skeleton::contractionStep(
      x, f.q, f.weights, qi, qd, at.x, si, sigma, f.params.mu, h, f.params.attraction_weight);
  return x + f.params.relaxation * (t - x);
}

TEST(ContractionStage, SamplesOnACylinderMoveTowardsTheAxis)
{
  // Radius 1: a neighbourhood beyond the radius reaches across the tube and pulls the
  // samples inwards, the more so the larger it is.
  for (const std::uint64_t seed : {1u, 2u}) {
    const Fixture f = cylinderFixture(seed);
      for (const double h : {1.5, 3.0}) {
      SampleState s(everyKth(f.q, 20));
      const double before = meanAxisDistance(s, 1.0, 5.0);
      EXPECT_NEAR(before, 1.0, 0.05);
      int calls = 0, last = 0;
      const int iterations = contractAtRadius(f.q, f.weights, s, h, f.params,
                                              [&](int it) {
                                                ++calls;
                                                EXPECT_EQ(it, last + 1);
                                                last = it;
                                              });
      EXPECT_GE(iterations, 1);
      EXPECT_LE(iterations, f.params.max_iterations_per_stage);
      EXPECT_EQ(calls, iterations);
      const double after = meanAxisDistance(s, 1.0, 5.0);
      EXPECT_LT(after, before - 0.03) << "seed " << seed << " h " << h;
      if (h > 2.0) {
        EXPECT_LT(after, 0.5 * before) << "seed " << seed << " h " << h;
      }
      for (const auto& x : s.x)
        EXPECT_TRUE(x.allFinite());
    }
  }
}

// Every 15th input point as a sample, every 9th of them a frozen branch point.
SampleState
partlyFrozenSamples(const Fixture& f)
{
  SampleState s(everyKth(f.q, 15));
  for (std::size_t i = 0; i < s.size(); i += 9)
    s.label[i] = SampleLabel::Branch;
  return s;
}

TEST(ContractionStage, OneIterationIsEquationFourInDoublePrecision)
{
  // One Jacobi step from the same iterate, recomputed with the double-precision building
  // blocks over brute-force neighbourhoods: x' = attraction + mu sigma repulsion (Eq. 4),
  // sigma from Eq. (2), frozen and removed samples in the repulsion as the stage has them;
  // as the paper has it (relaxation 1) and over-relaxed (the default).
  Fixture f = cylinderFixture(11);
  f.params.max_iterations_per_stage = 1;
  SampleState s = partlyFrozenSamples(f);
  for (std::size_t i = 4; i < s.size(); i += 13)
    s.label[i] = SampleLabel::Removed;
  const SampleState before = s;
  const double h = 0.7;
  for (const auto kind : {pcl::l1skeleton::AttractionWeight::L1Median,
                          pcl::l1skeleton::AttractionWeight::GaussianMean}) {
    f.params.attraction_weight = kind;
    for (const double omega : {1.0, 1.5, 1.9}) {
      f.params.relaxation = omega;
      s = before;
      contractAtRadius(f.q, f.weights, s, h, f.params, {});
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (!before.isMoving(i)) {
          EXPECT_EQ(s.x[i], before.x[i]);
          continue;
        }
        const Eigen::Vector3d want = referenceStep(f, before, i, h);
        EXPECT_LT((s.x[i] - want).norm(), 1e-5 * h) << i << " omega " << omega;
      }
    }
  }
}

TEST(ContractionStage, ConvergenceIsJudgedOnTheStepOfEquationFourNotOnTheRelaxedMove)
{
  // The tolerance is set between the mean step of Eq. (4) in the first iteration and the
  // mean move, omega times it: the stage must stop after that iteration, since the
  // residual of the fixed-point equation is what converges, whatever the relaxation.
  Fixture f = cylinderFixture(14);
  const SampleState before = partlyFrozenSamples(f);
  const double h = 0.7;
  f.params.relaxation = 1.0;
  double step = 0.0;
  int moving = 0;
  for (std::size_t i = 0; i < before.size(); ++i)
    if (before.isMoving(i)) {
      step += (referenceStep(f, before, i, h) - before.x[i]).norm();
      ++moving;
    }
  step /= moving;
  ASSERT_GT(step, 1e-3 * h);
  f.params.relaxation = 1.9;
  f.params.max_iterations_per_stage = 5;
  f.params.convergence_tolerance = 1.3 * step / h;
  SampleState s = before;
  EXPECT_EQ(contractAtRadius(f.q, f.weights, s, h, f.params, {}, false), 1);
  double moved = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (before.isMoving(i))
      moved += (s.x[i] - before.x[i]).norm();
  EXPECT_NEAR(moved / moving, 1.9 * step, 1e-4 * h); // the move itself is over the tolerance
  // Below the step of Eq. (4), the stage goes on.
  f.params.convergence_tolerance = 0.7 * step / h;
  s = before;
  EXPECT_GT(contractAtRadius(f.q, f.weights, s, h, f.params, {}, false), 1);
}

TEST(ContractionStage, EveryIterationIsEquationFourWhileTheInputRunsAreKept)
{
  // Each sample keeps the runs of input points it looked up until it has moved 0.08 h from
  // there: every iteration must still sum over exactly the input points within h of where
  // it is now. Each iteration is checked against one double-precision step from the iterate
  // before it over brute-force neighbourhoods.
  Fixture f = cylinderFixture(13);
  f.params.convergence_tolerance = 0.0;
  // The paper's step: over-relaxed, the samples move too far per iteration here for the
  // runs to be kept twice in a row (the relaxed step is checked in the test above).
  f.params.relaxation = 1.0;
  SampleState s = partlyFrozenSamples(f);
  const double h = 0.7;
  // Off the surface first, where some samples move a third of h per iteration; the stage
  // checked then moves them by 0.03-0.07 h per iteration.
  f.params.max_iterations_per_stage = 40;
  contractAtRadius(f.q, f.weights, s, h, f.params, {}, false);
  f.params.max_iterations_per_stage = 9;
  std::vector<SampleState> after{s}; // after[k]: the iterate after k iterations
  contractAtRadius(f.q, f.weights, s, h, f.params, [&](int) { after.push_back(s); }, false);
  ASSERT_EQ(after.size(), 10u);
  std::vector<double> step(after.size(), 0.0); // the farthest any sample moved in iteration k
  for (std::size_t k = 1; k < after.size(); ++k)
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!after[0].isMoving(i))
        continue;
      const Eigen::Vector3d want = referenceStep(f, after[k - 1], i, h);
      EXPECT_LT((after[k].x[i] - want).norm(), 1e-5 * h) << "iteration " << k << ", sample " << i;
      step[k] = std::max(step[k], (after[k].x[i] - after[k - 1].x[i]).norm());
    }
  // Two iterations in a row within the margin (the runs kept for the second), and more in
  // all (looked up again).
  double fewest_two = std::numeric_limits<double>::infinity(), all = 0.0;
  for (std::size_t k = 1; k < after.size(); ++k) {
    if (k > 1)
      fewest_two = std::min(fewest_two, step[k - 1] + step[k]);
    all += step[k];
  }
  EXPECT_LT(fewest_two, 0.08 * h);
  EXPECT_GT(all, 0.16 * h);
}

TEST(ContractionStage, CrowdedSampleNeighbourhoodsAreSubsampled)
{
  // 2500 samples on the cylinder: over 300 within h of each. The first iteration
  // uses them all and is Eq. (4) exactly; the second reads a subset of the samples, whose
  // repulsion and PCA must still be those of the full set, up to the estimate's noise.
  // (Without the thinning, which would drop most of them after the first iteration.)
  Fixture f = cylinderFixture(12);
  f.params.max_iterations_per_stage = 2;
  const double h = 2.0;
  SampleState s(f.q);
  SampleState first;
  contractAtRadius(
      f.q, f.weights, s, h, f.params,
      [&](int it) {
        if (it == 1)
          first = s;
      },
      false);
  ASSERT_EQ(first.size(), s.size());
  double worst = 0.0, moved = 0.0;
  for (std::size_t i = 0; i < s.size(); i += 25) {
    const Eigen::Vector3d& x = first.x[i];
    if (x.z() < 1.5 || x.z() > 4.5)
      continue; // away from the ends, where neighbourhoods are half as full
    std::size_t crowd = 0;
    const Eigen::Vector3d want = referenceStep(f, first, i, h, &crowd);
    ASSERT_GT(crowd, 300u); // crowded enough to be subsampled
    worst = std::max(worst, (s.x[i] - want).norm());
    moved = std::max(moved, (want - x).norm());
  }
  // The subset's repulsion is an estimate from 150+ samples: off by a few hundredths of h
  // at worst, a fraction of the step itself, and it averages out over the iterations.
  EXPECT_LT(worst, 0.02 * h);
  EXPECT_LT(worst, 0.25 * moved);
}

TEST(ContractionStage, CrowdedSamplesAreThinnedAfterTheFirstIteration)
{
  // 6000 samples on the cylinder, over twice kThinningTarget within h of most: after the
  // first iteration the crowd is thinned, and every survivor away from the ends still has
  // kThinningTarget others within h (brute force). 300 samples all keep moving.
  Fixture f = crowdedCylinderFixture(13);
  f.params.max_iterations_per_stage = 3;
  const double h = 3.0;
  {
    std::size_t crowded = 0;
    for (std::size_t i = 0; i < f.q.size(); ++i) {
      std::size_t others = 0;
      for (std::size_t k = 0; k < f.q.size(); ++k)
        others += k != i && (f.q[k] - f.q[i]).norm() <= h;
      crowded += others >= 2 * kThinningTarget;
    }
    ASSERT_GT(crowded, f.q.size() / 2); // the premise: most of the crowd is to be thinned
  }
  SampleState s(f.q);
  int calls = 0;
  std::size_t moving_after_first = 0;
  contractAtRadius(f.q, f.weights, s, h, f.params, [&](int it) {
    ++calls;
    if (it == 1)
      for (std::size_t i = 0; i < s.size(); ++i)
        moving_after_first += s.isMoving(i);
  });
  EXPECT_EQ(calls, 3);
  std::size_t moving = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    moving += s.isMoving(i);
  EXPECT_EQ(moving, moving_after_first); // thinned once, in the first iteration only
  EXPECT_LT(moving, s.size() / 2);
  EXPECT_GT(moving, s.size() / 16);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.isMoving(i) || s.x[i].z() < 2.0 || s.x[i].z() > 4.0)
      continue;
    std::size_t others = 0;
    for (std::size_t k = 0; k < s.size(); ++k)
      others += k != i && s.isMoving(k) && (s.x[k] - s.x[i]).norm() <= h;
    EXPECT_GE(static_cast<double>(others), kThinningTarget) << i;
  }

  SampleState sparse(everyKth(f.q, 20));  // 300 samples
  contractAtRadius(f.q, f.weights, sparse, h, f.params, {});
  for (std::size_t i = 0; i < sparse.size(); ++i)
    EXPECT_TRUE(sparse.isMoving(i)) << i;

  SampleState unthinned(f.q);
  contractAtRadius(f.q, f.weights, unthinned, h, f.params, {}, false);
  for (std::size_t i = 0; i < unthinned.size(); ++i)
    EXPECT_TRUE(unthinned.isMoving(i)) << i;
}

TEST(ContractionStage, FrozenAndRemovedSamplesStayPut)
{
  const Fixture f = cylinderFixture(3);
  SampleState s(everyKth(f.q, 25));
  Random rng(4);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto pick = rng.index(4);
    if (pick == 0)
      s.label[i] = SampleLabel::Branch;
    else if (pick == 1)
      s.label[i] = SampleLabel::Removed;
    else if (pick == 2)
      s.label[i] = SampleLabel::Bridge;
  }
  const SampleState before = s;
  contractAtRadius(f.q, f.weights, s, 0.8, f.params, {});
  int moved = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.isMoving(i))
      EXPECT_EQ(s.x[i], before.x[i]) << "sample " << i << " is frozen or removed";
    else
      moved += s.x[i] != before.x[i];
    EXPECT_EQ(s.label[i], before.label[i]);
  }
  EXPECT_GT(moved, 0); // bridges and non-branch samples do contract
}

TEST(ContractionStage, RemovedSamplesAreIgnored)
{
  // The same moving samples with removed samples interleaved among them, or without them:
  // the moving samples end at the same places.
  const Fixture f = cylinderFixture(5);
  const Points base = everyKth(f.q, 30);
  Points with_removed;
  std::vector<int> slot; // where each base sample sits in the longer list
  Random rng(6);
  for (const auto& p : base) {
    if (rng.index(3) == 0)
      with_removed.push_back(p + Eigen::Vector3d(0.05, -0.05, 0.02)); // right beside it
    slot.push_back(static_cast<int>(with_removed.size()));
    with_removed.push_back(p);
  }
  SampleState plain(base), mixed(with_removed);
  std::vector<char> is_base(with_removed.size(), 0);
  for (const int k : slot)
    is_base[static_cast<std::size_t>(k)] = 1;
  for (std::size_t i = 0; i < mixed.size(); ++i)
    if (!is_base[i])
      mixed.label[i] = SampleLabel::Removed;
  const int n_plain = contractAtRadius(f.q, f.weights, plain, 0.8, f.params, {});
  const int n_mixed = contractAtRadius(f.q, f.weights, mixed, 0.8, f.params, {});
  EXPECT_EQ(n_plain, n_mixed);
  for (std::size_t k = 0; k < base.size(); ++k)
    // Single-precision sums: entries of one cell may be summed in another order.
    EXPECT_LT((plain.x[k] - mixed.x[static_cast<std::size_t>(slot[k])]).norm(), 1e-5) << k;
  for (std::size_t i = 0; i < mixed.size(); ++i)
    if (!is_base[i]) {
      EXPECT_EQ(mixed.x[i], with_removed[i]);
    }
}

TEST(ContractionStage, ResultDoesNotDependOnThreads)
{
  // More moving samples than the size at which the loop runs in parallel.
  Fixture f = cylinderFixture(7);
  SampleState start(everyKth(f.q, 10));
  for (std::size_t i = 0; i < start.size(); i += 7)
    start.label[i] = SampleLabel::Branch;
  f.params.max_iterations_per_stage = 4;
  f.params.threads = 1;
  SampleState one = start;
  const int n_one = contractAtRadius(f.q, f.weights, one, 0.6, f.params, {});
  for (const int threads : {2, 4}) {
    f.params.threads = threads;
    SampleState many = start;
    EXPECT_EQ(contractAtRadius(f.q, f.weights, many, 0.6, f.params, {}), n_one);
    EXPECT_EQ(many.x, one.x) << threads << " threads";
  }
  // A crowd that is thinned after the first iteration: the same survivors, the same moves.
  Fixture c = crowdedCylinderFixture(7);
  c.params.max_iterations_per_stage = 2;
  c.params.threads = 1;
  SampleState crowd_one(c.q);
  const int n_crowd = contractAtRadius(c.q, c.weights, crowd_one, 3.0, c.params, {});
  c.params.threads = 3;
  SampleState crowd_many(c.q);
  EXPECT_EQ(contractAtRadius(c.q, c.weights, crowd_many, 3.0, c.params, {}), n_crowd);
  EXPECT_EQ(crowd_many.label, crowd_one.label);
  EXPECT_EQ(crowd_many.x, crowd_one.x);
  EXPECT_LT(std::count(crowd_one.label.begin(), crowd_one.label.end(), SampleLabel::NonBranch),
            static_cast<std::ptrdiff_t>(c.q.size() / 2));
  // Without density weights, and with the Gaussian attraction, too.
  f.params.attraction_weight = pcl::l1skeleton::AttractionWeight::GaussianMean;
  f.params.threads = 1;
  SampleState g1 = start;
  contractAtRadius(f.q, {}, g1, 0.6, f.params, {});
  f.params.threads = 3;
  SampleState g3 = start;
  contractAtRadius(f.q, {}, g3, 0.6, f.params, {});
  EXPECT_EQ(g1.x, g3.x);
}

TEST(ContractionStage, NothingToMoveRunsNoIteration)
{
  const Fixture f = cylinderFixture(8);
  SampleState s(everyKth(f.q, 100));
  for (auto& l : s.label)
    l = SampleLabel::Branch;
  s.label[0] = SampleLabel::Removed;
  const Points before = s.x;
  bool called = false;
  EXPECT_EQ(contractAtRadius(f.q, f.weights, s, 0.8, f.params, [&](int) { called = true; }), 0);
  EXPECT_FALSE(called);
  EXPECT_EQ(s.x, before);
  SampleState empty;
  EXPECT_EQ(contractAtRadius(f.q, f.weights, empty, 0.8, f.params, {}), 0);
}

TEST(ContractionStage, ConvergedSamplesStopEarly)
{
  // A generous tolerance stops the stage after the first iteration.
  Fixture f = cylinderFixture(9);
  f.params.convergence_tolerance = 10.0;
  f.params.max_iterations_per_stage = 30;
  SampleState s(everyKth(f.q, 40));
  EXPECT_EQ(contractAtRadius(f.q, f.weights, s, 0.8, f.params, {}), 1);
}

} // namespace
