/*
 * Whole-method tests on synthetic scans with known centerlines: topology (components,
 * loops, junctions) and geometry (coverage of the true centerline, nodes inside the tube),
 * clean and degraded as scanners degrade data, with the library's defaults only (a test of
 * one graph rule on the scan where it was seen to matter runs with the paper's contraction,
 * l1test::paperContraction, which drew that scan).
 */
#include "method_test_utils.h"

#include <tuple>

namespace
{
using l1test::syn::Shape;

struct Case
{
  Shape shape;
  const char* degradation;
};

class ShapeTest : public ::testing::TestWithParam<Case>
{};

constexpr std::size_t kPoints = 20000;

TEST_P(ShapeTest, TopologyAndGeometryMatchTheTruth)
{
  const Case c = GetParam();
  const l1test::Run run = l1test::skeletonizeShape(c.shape, c.degradation, kPoints);
  ASSERT_TRUE(run.ok);
  l1test::expectValidSkeleton(run.skeleton, kPoints);
  const auto& m = run.metrics;
  EXPECT_EQ(m.components, 1);
  EXPECT_EQ(m.loops, m.truth_loops);
  EXPECT_GE(m.coverage, 0.9) << "fraction of the true centerline within the tube radius of the skeleton";
  EXPECT_GE(m.precision, 0.9) << "fraction of the skeleton within the tube radius of the truth";
  EXPECT_GE(l1test::fractionOfNodesInsideTube(run.skeleton, run.truth), 0.9) << "nodes inside the tube";
  EXPECT_EQ(l1test::fractionOfNodesInsideTube(run.skeleton, run.truth, 2.0), 1.0)
      << "every node within twice the tube radius of the centerline";
  if (c.shape == Shape::Y) {
    EXPECT_EQ(m.junctions, 1);
    EXPECT_EQ(m.ends, 3);
  }
}

TEST(Centring, AThinTubeScannedWithEveryDefectIsReCentred)
{
  // One view (half the tube), noise, outliers and a density ramp together. The contraction
  // leaves a one-sided tube's skeleton on the seen side, 0.6-0.7 of the radius off the
  // axis; the re-centering fits the arcs of the cross-sections, which on this thin helix
  // (radius 0.1, h0 about 0.18) only works in sections near the tube's own size.
  const l1test::Run run = l1test::skeletonizeShape(Shape::Helix, "all", kPoints);
  ASSERT_TRUE(run.ok);
  EXPECT_LT(run.metrics.centring_median, 0.45);
}

TEST(Centring, ThinArmsOfANoisyScanAreReCentred)
{
  // The noise preset is 0.5% of the box diagonal: a fifth of the star's arm radius or more,
  // so every fit of its sections has an RMS above max_rms_ratio. The loose fit of a noisy
  // tube (pinned centre, no lack of fit, away from the joint) takes them: centring median
  // 0.03 instead of the contraction's 0.16 of the radius.
  const l1test::Run run = l1test::skeletonizeShape(Shape::Star, "noise", kPoints, 0);
  ASSERT_TRUE(run.ok);
  EXPECT_LT(run.metrics.centring_median, 0.08);
}

TEST(Centring, TubesScannedFromOneSideAreReCentred)
{
  // One view: the contraction leaves the nodes by the seen surface, where the points about
  // them give a fraction of the tube's radius, and at that scale every section's centre was
  // too far to take (centring median 0.83 of the radius on the torus, 0.79 on the Y). The
  // sections' circles measure the tubes, and the fits at their scale take the centres.
  for (const Shape shape : {Shape::Torus, Shape::Y}) {
    const l1test::Run run = l1test::skeletonizeShape(shape, "missing", kPoints, 0);
    ASSERT_TRUE(run.ok);
    EXPECT_LT(run.metrics.centring_median, 0.2) << l1test::syn::shapeName(shape);
  }
}

TEST(Components, AHelixWithAStretchHiddenFromTheScannerIsOnePiece)
{
  // One view of the helix at this seed misses a stretch of a coil behind the one in front:
  // the skeleton comes out in two pieces whose ends, off-centre by the seen surface, did
  // not face each other. Re-centred, they do, and joinFacingPieces joins them; without it
  // the skeleton has two components and four ends. (The scenario is that of the paper's
  // contraction; the default one, over-relaxed, draws this scan otherwise.)
  const l1test::Run run =
      l1test::skeletonizeShape(Shape::Helix, "missing", kPoints, 1, l1test::paperContraction);
  ASSERT_TRUE(run.ok);
  EXPECT_EQ(run.metrics.components, 1);
  EXPECT_EQ(run.metrics.ends, 2);
  EXPECT_EQ(run.metrics.loops, 0);
  EXPECT_GT(run.metrics.coverage, 0.95);
}

TEST(Loops, ACubeScannedWithEveryDefectKeepsItsFiveLoops)
{
  // At this seed one edge's branch stops about 0.45 short of the branch it
  // runs into: the points of the two do not touch there, and the end faces the other
  // branch's interior, not another end. Joined to that branch (joinEndsToBranches) the
  // cube keeps its fifth loop; without it the skeleton has four and one end.
  const l1test::Run run = l1test::skeletonizeShape(Shape::CubeWireframe, "all", kPoints, 0);
  ASSERT_TRUE(run.ok);
  EXPECT_EQ(run.metrics.components, 1);
  EXPECT_EQ(run.metrics.loops, 5);
  EXPECT_EQ(run.metrics.ends, 0);
}

TEST(Loops, ARingScannedThinlyOnOneSideKeepsItsLoop)
{
  // The non-uniform torus at this seed is scanned up to ten times thinner on one side. The
  // contraction leaves a gap of 1.5 there, longer than the reach of a straight join, and on
  // the arc its chord leaves the tube. The walk along the tube's cross-sections
  // (joinEndsAlongTubes) closes it; without the walk the skeleton has no loop and two ends.
  const l1test::Run run = l1test::skeletonizeShape(Shape::Torus, "nonuniform", kPoints, 0);
  ASSERT_TRUE(run.ok);
  EXPECT_EQ(run.metrics.components, 1);
  EXPECT_EQ(run.metrics.loops, 1);
  EXPECT_EQ(run.metrics.ends, 0);
  EXPECT_GT(run.metrics.coverage, 0.95);
}

TEST(Loops, AHelixScannedThinlyGetsNoFalseLoop)
{
  // On the non-uniform helix at this seed the contraction lays a chain across the gap
  // between two coils, where the scan is thin: a false loop. The data around that chain
  // run along the coils, across it (cutUnsupportedCycleChains); without the cut the
  // skeleton has 1 loop and precision 0.881. (With the paper's contraction; the default
  // one draws this scan otherwise.)
  const l1test::Run run =
      l1test::skeletonizeShape(Shape::Helix, "nonuniform", kPoints, 0, l1test::paperContraction);
  ASSERT_TRUE(run.ok);
  EXPECT_EQ(run.metrics.components, 1);
  EXPECT_EQ(run.metrics.loops, 0);
  EXPECT_EQ(run.metrics.ends, 2);
  EXPECT_GT(run.metrics.precision, 0.9);
}

TEST(Loops, ACubeScannedSparselyOnOneEdgeKeepsAllItsLoops)
{
  // On the non-uniform cube at this seed the contraction draws no sample on one vertical
  // edge, where the scan is thinnest: its points are assigned to no node, and
  // recoverUncoveredTubes lays a chain along them. Without it the skeleton has 4 loops of
  // 5 and coverage 0.899. (With the paper's contraction; the default one draws this scan
  // otherwise.)
  const l1test::Run run = l1test::skeletonizeShape(Shape::CubeWireframe, "nonuniform", kPoints, 0,
                                                   l1test::paperContraction);
  ASSERT_TRUE(run.ok);
  EXPECT_EQ(run.metrics.components, 1);
  EXPECT_EQ(run.metrics.loops, 5);
  EXPECT_GT(run.metrics.coverage, 0.95);
  EXPECT_GT(run.metrics.precision, 0.95);
}

std::string
caseName(const ::testing::TestParamInfo<Case>& info)
{
  return l1test::syn::shapeName(info.param.shape) + "_" + info.param.degradation;
}

// Issue 2's shapes: loops 1 (torus), 2 (two rods with rungs), 5 (cube wireframe); the Y's
// junction; each clean, with 0.5% noise, 5% outliers and a one-sided (half missing) scan.
INSTANTIATE_TEST_SUITE_P(Shapes,
                         ShapeTest,
                         ::testing::Values(Case{Shape::Torus, "clean"},
                                           Case{Shape::Torus, "noise"},
                                           Case{Shape::Torus, "outliers"},
                                           Case{Shape::Torus, "missing"},
                                           Case{Shape::Ladder, "clean"},
                                           Case{Shape::Ladder, "noise"},
                                           Case{Shape::Ladder, "outliers"},
                                           Case{Shape::Ladder, "missing"},
                                           Case{Shape::CubeWireframe, "clean"},
                                           Case{Shape::CubeWireframe, "noise"},
                                           Case{Shape::CubeWireframe, "outliers"},
                                           Case{Shape::CubeWireframe, "missing"},
                                           Case{Shape::Y, "clean"},
                                           Case{Shape::Y, "noise"},
                                           Case{Shape::Y, "outliers"},
                                           Case{Shape::Y, "missing"}),
                         caseName);

} // namespace
