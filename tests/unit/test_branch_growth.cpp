/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Bridges, joints and clean-up of Section 4.2 on small hand-built sample states: which
 * sample becomes a bridge at a branch end, how bridges collapse into joints (position,
 * labels, links), and which stray samples are removed.
 */
#include <pcl_l1skeleton/branches/branch_growth.h>
#include <pcl_l1skeleton/common/sample_state.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using pcl::SampleLabel;
using pcl::l1skeleton::branchEndDirection;
using pcl::l1skeleton::collapseBridgesIntoJoints;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::removeStraySamples;
using pcl::l1skeleton::SampleState;
using pcl::l1skeleton::selectBridgePoints;

constexpr double kPi = 3.14159265358979323846;

// A state whose first `count` samples form a frozen branch along +x from `start`, spaced
// 0.1, linked in order; the other samples are non-branch.
SampleState
withBranch(const Points& others, const Eigen::Vector3d& start, int count, double h = 0.3)
{
  Points x;
  for (int i = 0; i < count; ++i)
    x.push_back(start + Eigen::Vector3d(0.1 * i, 0, 0));
  x.insert(x.end(), others.begin(), others.end());
  SampleState s(x);
  std::vector<int> chain;
  for (int i = 0; i < count; ++i) {
    s.label[static_cast<std::size_t>(i)] = SampleLabel::Branch;
    s.frozen_h[static_cast<std::size_t>(i)] = h;
    if (i > 0)
      s.links.link(i - 1, i);
    chain.push_back(i);
  }
  s.branches.push_back(chain);
  return s;
}

// withBranch's chain 0..5 along +x, then a last step of 0.01 that turns to +y (sample 6,
// at (0.501, 0.01, 0)), as traces through crowded samples take; `others` follow from 7.
SampleState
withTurningEnd(const Points& others)
{
  Points extra = {{0.501, 0.01, 0}};
  extra.insert(extra.end(), others.begin(), others.end());
  SampleState s = withBranch(extra, {0, 0, 0}, 6);
  s.label[6] = SampleLabel::Branch;
  s.links.link(5, 6);
  s.branches.front().push_back(6);
  return s;
}

TEST(BridgePoints, NearestSampleAheadOfEachEnd)
{
  // Branch 0..5 from x = 0 to x = 0.5. Ahead of the back end (x = 0.5): 6 and 7; behind
  // it but nearer: 8. Ahead of the front end (x = 0): 9. Too far: 10.
  const Points others = {
      {0.75, 0.05, 0},  // 6: ahead of the back end, 0.255 away
      {0.66, 0.0, 0.0}, // 7: ahead, nearer: the bridge
      {0.45, 0.12, 0},  // 8: nearer still but behind the end
      {-0.2, 0.0, 0.1}, // 9: ahead of the front end
      {1.2, 0, 0},      // 10: ahead but beyond h
  };
  SampleState s = withBranch(others, {0, 0, 0}, 6);
  EXPECT_EQ(selectBridgePoints(s, 0.3), 2);
  EXPECT_TRUE(s.links.linked(5, 7));
  EXPECT_TRUE(s.links.linked(0, 9));
  EXPECT_EQ(s.label[7], SampleLabel::Bridge);
  EXPECT_EQ(s.label[9], SampleLabel::Bridge);
  for (const std::size_t i : {6u, 8u, 10u}) {
    EXPECT_EQ(s.label[i], SampleLabel::NonBranch) << i;
    EXPECT_EQ(s.links.degree(static_cast<int>(i)), 0) << i;
  }
  // Both ends are connected now: a second call makes nothing.
  EXPECT_EQ(selectBridgePoints(s, 0.3), 0);
}

TEST(BridgePoints, AheadMeansBelowNinetyDegrees)
{
  // A single candidate at 85, then at 95 degrees from the outward direction of the end.
  for (const double deg : {85.0, 95.0}) {
    const double a = deg * kPi / 180.0;
    const Eigen::Vector3d end(0.5, 0, 0);
    const Points others = {end + 0.2 * Eigen::Vector3d(std::cos(a), std::sin(a), 0)};
    SampleState s = withBranch(others, {0, 0, 0}, 6);
    const int made = selectBridgePoints(s, 0.3);
    EXPECT_EQ(made, deg < 90.0 ? 1 : 0) << deg << " degrees";
    EXPECT_EQ(s.links.linked(5, 6), deg < 90.0);
  }
}

TEST(BridgePoints, OnlyMovingSamplesAndFreeEnds)
{
  // Ahead of the back end: a frozen branch sample and a removed one, both nearer than the
  // non-branch sample further on; only the latter can be a bridge.
  const Points others = {{0.55, 0, 0}, {0.58, 0, 0}, {0.7, 0, 0}};
  SampleState s = withBranch(others, {0, 0, 0}, 6);
  s.label[6] = SampleLabel::Branch;
  s.label[7] = SampleLabel::Removed;
  EXPECT_EQ(selectBridgePoints(s, 0.3), 1);
  EXPECT_TRUE(s.links.linked(5, 8));
  // An end already linked beyond its chain gets no bridge.
  const Points more = {{0.7, 0, 0}, {-0.2, 0, 0}};
  SampleState t = withBranch(more, {0, 0, 0}, 6);
  t.links.link(5, 6); // connected already (say, to a joint)
  EXPECT_EQ(selectBridgePoints(t, 0.3), 1);
  EXPECT_TRUE(t.links.linked(0, 7));
  EXPECT_EQ(t.label[6], SampleLabel::NonBranch);
  // An existing bridge (still moving) can serve a second branch: it then links both.
  SampleState u = withBranch({{0.7, 0, 0}}, {0, 0, 0}, 6);
  for (int i = 0; i < 6; ++i)
    u.x.push_back(Eigen::Vector3d(1.4 - 0.1 * i, 0, 0)); // a second branch coming back
  u.label.resize(u.x.size(), SampleLabel::Branch);
  u.frozen_h.resize(u.x.size(), 0.3);
  u.links = pcl::l1skeleton::LinkGraph(u.x.size());
  for (int i = 1; i < 6; ++i)
    u.links.link(i - 1, i);
  std::vector<int> second;
  for (int i = 7; i < 13; ++i) {
    if (i > 7)
      u.links.link(i - 1, i);
    second.push_back(i);
  }
  u.branches.push_back(second);
  EXPECT_EQ(selectBridgePoints(u, 0.3), 2);
  EXPECT_EQ(u.links.neighbors(6), (std::vector<int>{5, 12}));
  EXPECT_EQ(u.label[6], SampleLabel::Bridge);
}

TEST(Joints, BridgesWithinTheRadiusCollapseToTheirMean)
{
  // Three branches with ends near one point; their bridges 18, 19, 20 lie within the joint
  // radius of each other (19 links to 18 and 20 only through the chain of distances).
  Points x;
  for (int i = 0; i < 6; ++i)
    x.emplace_back(-1.0 + 0.1 * i, 0, 0); // branch A: 0..5, end 5 at (-0.5, 0, 0)
  for (int i = 0; i < 6; ++i)
    x.emplace_back(1.0 - 0.1 * i, 0, 0); // branch B: 6..11, end 11 at (0.5, 0, 0)
  for (int i = 0; i < 6; ++i)
    x.emplace_back(0, 1.0 - 0.1 * i, 0); // branch C: 12..17, end 17 at (0, 0.5, 0)
  x.emplace_back(-0.12, 0, 0);  // 18: bridge of A
  x.emplace_back(0.0, 0.05, 0); // 19: bridge of C
  x.emplace_back(0.12, 0, 0);   // 20: bridge of B
  x.emplace_back(3, 3, 3);      // 21: a lone bridge far away, one link
  x.emplace_back(3, 3, 3.1);    // 22: its branch end (frozen)
  SampleState s(x);
  for (int b = 0; b < 3; ++b) {
    std::vector<int> chain;
    for (int i = 0; i < 6; ++i) {
      const int v = 6 * b + i;
      s.label[static_cast<std::size_t>(v)] = SampleLabel::Branch;
      if (i > 0)
        s.links.link(v - 1, v);
      chain.push_back(v);
    }
    s.branches.push_back(chain);
  }
  s.label[22] = SampleLabel::Branch;
  for (const int b : {18, 19, 20, 21})
    s.label[static_cast<std::size_t>(b)] = SampleLabel::Bridge;
  s.links.link(5, 18);
  s.links.link(17, 19);
  s.links.link(11, 20);
  s.links.link(22, 21);

  EXPECT_EQ(collapseBridgesIntoJoints(s, 0.14, 0.4), 1);
  // The lowest index keeps the joint, at the mean of the three.
  const Eigen::Vector3d mean = (x[18] + x[19] + x[20]) / 3.0;
  EXPECT_LT((s.x[18] - mean).norm(), 1e-15);
  EXPECT_EQ(s.label[18], SampleLabel::Branch);
  EXPECT_DOUBLE_EQ(s.frozen_h[18], 0.4);
  EXPECT_EQ(s.label[19], SampleLabel::Removed);
  EXPECT_EQ(s.label[20], SampleLabel::Removed);
  // All the links of the cluster end on the joint; the absorbed bridges keep none.
  EXPECT_EQ(s.links.neighbors(18), (std::vector<int>{5, 11, 17}));
  EXPECT_EQ(s.links.degree(19), 0);
  EXPECT_EQ(s.links.degree(20), 0);
  // The lone bridge of a single branch keeps contracting, untouched.
  EXPECT_EQ(s.label[21], SampleLabel::Bridge);
  EXPECT_EQ(s.x[21], x[21]);
  EXPECT_EQ(s.links.neighbors(21), (std::vector<int>{22}));
}

TEST(Joints, ABridgeOfTwoEndsIsAJointAlready)
{
  Points x = {{0, 0, 0}, {0.1, 0, 0}, {0.3, 0, 0}, {0.5, 0, 0}, {0.6, 0, 0}};
  SampleState s(x);
  for (const int v : {0, 1, 3, 4})
    s.label[static_cast<std::size_t>(v)] = SampleLabel::Branch;
  s.label[2] = SampleLabel::Bridge;
  s.links.link(0, 1);
  s.links.link(3, 4);
  s.links.link(1, 2);
  s.links.link(2, 3);
  EXPECT_EQ(collapseBridgesIntoJoints(s, 0.05, 0.2), 1);
  EXPECT_EQ(s.label[2], SampleLabel::Branch);
  EXPECT_EQ(s.x[2], x[2]);
  EXPECT_EQ(s.links.neighbors(2), (std::vector<int>{1, 3}));
  // Nothing left to do.
  EXPECT_EQ(collapseBridgesIntoJoints(s, 0.05, 0.2), 0);
  // Bridges farther apart than the radius stay separate.
  SampleState t({{0, 0, 0}, {1, 0, 0}});
  t.label[0] = t.label[1] = SampleLabel::Bridge;
  EXPECT_EQ(collapseBridgesIntoJoints(t, 0.5, 0.2), 0);
  EXPECT_EQ(t.label[0], SampleLabel::Bridge);
  EXPECT_EQ(t.label[1], SampleLabel::Bridge);
}

TEST(StraySamples, IsolatedAndBesideABranchGoAheadOfAnEndStays)
{
  const double h = 0.4;
  // Branch 0..5 along x from 0 to 0.5.
  const Points others = {
      {0.25, 0.1, 0},    // 6: beside the branch interior, within h/2: removed
      {0.62, 0.0, 0.0},  // 7: ahead of the end, within h/2: kept
      {0.5, 0.15, 0.0},  // 8: beside the end (90 degrees), within h/2: removed
      {5, 5, 5},         // 9: alone: removed
      {2, 0, 0},         // 10 and 11: a pair away from the branch: kept
      {2.1, 0, 0},       // 11
      {-3, 0, 0},        // 12: alone except for a removed sample: removed
      {-3.1, 0, 0},      // 13: already removed
      {0.25, -0.3, 0},   // 14: beyond h/2 of the branch with neighbours: kept
  };
  SampleState s = withBranch(others, {0, 0, 0}, 6);
  s.label[13] = SampleLabel::Removed;
  const int removed = removeStraySamples(s, h);
  EXPECT_EQ(removed, 4);
  for (const std::size_t i : {6u, 8u, 9u, 12u, 13u})
    EXPECT_EQ(s.label[i], SampleLabel::Removed) << i;
  for (const std::size_t i : {7u, 10u, 11u, 14u})
    EXPECT_EQ(s.label[i], SampleLabel::NonBranch) << i;
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_EQ(s.label[i], SampleLabel::Branch);
}

TEST(StraySamples, TheSameVerdictsWhateverTheThreads)
{
  // Above 1024 samples the loop runs in parallel. Sparse samples (some alone within h) and
  // a branch through them (some beside it), so that both rules remove and some stay.
  const double h = 0.15;
  const Points others = unit::boxCloud(3000, -1.0, 1.0, 7);
  const SampleState start = withBranch(others, {-0.5, 0.0, 0.0}, 11, h);
  std::vector<SampleLabel> first;
  int first_removed = -1;
  for (const int threads : {1, 2, 3}) {
    SampleState s = start;
    const int removed = removeStraySamples(s, h, threads);
    if (first_removed < 0) {
      first_removed = removed;
      first = s.label;
      continue;
    }
    EXPECT_EQ(removed, first_removed) << threads;
    EXPECT_EQ(s.label, first) << threads;
  }
  EXPECT_GT(first_removed, 0);
  EXPECT_LT(first_removed, 3000);
}

TEST(BranchEnds, OutwardDirectionOverASpan)
{
  SampleState s = withTurningEnd({});
  const std::vector<int>& chain = s.branches.front();
  const auto expect_from = [&](const Eigen::Vector3d& got, int end, int inner) {
    const Eigen::Vector3d want =
        (s.x[static_cast<std::size_t>(end)] - s.x[static_cast<std::size_t>(inner)]).normalized();
    EXPECT_NEAR((got - want).norm(), 0.0, 1e-15) << got.transpose() << " vs " << want.transpose();
  };
  // Span 0: the last step alone, which points mostly along +y.
  expect_from(branchEndDirection(s, chain, false, 0.0), 6, 5);
  // Span 0.25: the first sample at least 0.25 from the end is x = 0.2 (x = 0.3 is 0.2012
  // away): the direction is +x within 2 degrees.
  const Eigen::Vector3d back = branchEndDirection(s, chain, false, 0.25);
  expect_from(back, 6, 2);
  EXPECT_GT(back.x(), std::cos(2.0 * kPi / 180.0));
  // The front end looks the other way; a span longer than the chain reaches the far end.
  expect_from(branchEndDirection(s, chain, true, 0.25), 0, 3);
  expect_from(branchEndDirection(s, chain, true, 10.0), 0, 6);
  // No direction from fewer than two samples, nor from coincident ones.
  EXPECT_TRUE(branchEndDirection(s, {3}, true, 0.25).isZero());
  SampleState same({{1, 1, 1}, {1, 1, 1}});
  EXPECT_TRUE(branchEndDirection(same, {0, 1}, false, 0.25).isZero());
}

TEST(StraySamples, AheadOfAnEndWhoseLastStepTurns)
{
  // Crowded samples make traces take tiny steps in any direction: the branch of the test
  // above, ending with a step of 0.01 towards +y. Sample 7 lies straight ahead along +x,
  // 0.2 from the end; by the last step alone it would be beside the end (87 degrees off).
  SampleState s = withTurningEnd({{0.7, 0.0, 0.0}});
  EXPECT_EQ(removeStraySamples(s, 0.5), 0);
  EXPECT_EQ(s.label[7], SampleLabel::NonBranch);
  // One beside the end at that distance still goes.
  SampleState t = withTurningEnd({{0.501, 0.21, 0.0}});
  EXPECT_EQ(removeStraySamples(t, 0.5), 1);
  EXPECT_EQ(t.label[7], SampleLabel::Removed);
}

TEST(StraySamples, BridgesAndBranchSamplesAreNeverRemoved)
{
  // A bridge all alone, and one right beside a branch interior.
  SampleState s = withBranch({{9, 9, 9}, {0.25, 0.05, 0}}, {0, 0, 0}, 6);
  s.label[6] = SampleLabel::Bridge;
  s.label[7] = SampleLabel::Bridge;
  EXPECT_EQ(removeStraySamples(s, 0.4), 0);
  EXPECT_EQ(s.label[6], SampleLabel::Bridge);
  EXPECT_EQ(s.label[7], SampleLabel::Bridge);
  // A lone branch sample stays too.
  SampleState t({{0, 0, 0}});
  t.label[0] = SampleLabel::Branch;
  EXPECT_EQ(removeStraySamples(t, 0.4), 0);
  // The decision is made on the state before any removal: 7 sees only 6 within h, and 6
  // goes for lying beside the branch; 7 still counts 6 as its neighbour and stays.
  SampleState u = withBranch({{0.25, 0.15, 0}, {0.25, 0.53, 0}}, {0, 0, 0}, 6);
  EXPECT_EQ(removeStraySamples(u, 0.4), 1);
  EXPECT_EQ(u.label[6], SampleLabel::Removed);
  EXPECT_EQ(u.label[7], SampleLabel::NonBranch);
}

} // namespace
