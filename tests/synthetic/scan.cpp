/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/centerline_distance.h>
#include <pcl_l1skeleton/synthetic/degradation.h>
#include <pcl_l1skeleton/synthetic/scan.h>
#include <pcl_l1skeleton/synthetic/shapes.h>
#include <pcl_l1skeleton/synthetic/tube_surface.h>

#include "synthetic/brute_force.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace pcl::l1skeleton::synthetic;
using pcl::l1skeleton::Points;

namespace
{
Degradation
preset(const std::string& name)
{
  Degradation d;
  EXPECT_TRUE(degradationPreset(name, d)) << name;
  return d;
}

/** \brief Lexicographic order, to compare point sets regardless of order. */
Points
sorted(Points p)
{
  std::sort(p.begin(), p.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return p;
}

/** \brief The point of the centerline closest to p (brute force over the edges). */
Eigen::Vector3d
closestAxisPoint(const Centerline& c, const Eigen::Vector3d& p)
{
  Eigen::Vector3d best = c.nodes[0];
  for (const auto& e : c.edges) {
    const Eigen::Vector3d &a = c.nodes[e[0]], &b = c.nodes[e[1]];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    if ((a + t * (b - a) - p).norm() < (best - p).norm())
      best = a + t * (b - a);
  }
  return best;
}

/** \brief Brute-force sight line on tubes of constant radius r (capsules): the smallest
 *  distance from the segment [from, to] to any edge, by golden-section search. */
double
sightClearance(const Centerline& c, const Eigen::Vector3d& from, const Eigen::Vector3d& to)
{
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < c.edges.size(); ++k) {
    const Eigen::Vector3d &a = c.nodes[c.edges[k][0]], &b = c.nodes[c.edges[k][1]];
    const double r = c.radius[c.edges[k][0]];
    // Skip edges that cannot do better (a lower bound through the edge's midpoint).
    if (brute::pointSegment(0.5 * (a + b), from, to) - 0.5 * (b - a).norm() - r > lowest)
      continue;
    lowest = std::min(lowest, brute::segmentSegment(from, to, a, b) - r);
  }
  return lowest;
}
} // namespace

TEST(SyntheticScan, PresetsAndTheirChecks)
{
  EXPECT_EQ(degradationPresetNames(),
            (std::vector<std::string>{"clean", "noise", "outliers", "missing", "nonuniform", "all"}));
  const Degradation clean = preset("clean");
  EXPECT_EQ(clean.noise, 0.0);
  EXPECT_EQ(clean.outliers, 0.0);
  EXPECT_EQ(clean.views, 0);
  EXPECT_EQ(clean.nonuniform, 0.0);
  EXPECT_EQ(preset("noise").noise, 0.005);
  EXPECT_EQ(preset("outliers").outliers, 0.05);
  EXPECT_EQ(preset("missing").views, 1);
  EXPECT_EQ(preset("nonuniform").nonuniform, 1.0);
  const Degradation all = preset("all");
  EXPECT_EQ(all.noise, 0.005);
  EXPECT_EQ(all.outliers, 0.05);
  EXPECT_EQ(all.views, 1);
  EXPECT_EQ(all.nonuniform, 1.0);
  Degradation d = all;
  EXPECT_FALSE(degradationPreset("dirty", d));
  EXPECT_EQ(d.views, 1); // untouched

  std::string error;
  for (const std::string& name : degradationPresetNames())
    EXPECT_TRUE(checkDegradation(preset(name), error)) << name << ": " << error;
  const auto expectBad = [](Degradation bad, const std::string& field) {
    std::string message;
    EXPECT_FALSE(checkDegradation(bad, message));
    EXPECT_NE(message.find(field), std::string::npos) << message;
    EXPECT_TRUE(makeScan(makeY(), 100, bad, 1).empty());
  };
  d = Degradation();
  d.noise = -0.1;
  expectBad(d, "noise");
  d = Degradation();
  d.noise = std::nan("");
  expectBad(d, "noise");
  d = Degradation();
  d.outliers = 1.5;
  expectBad(d, "outliers");
  d = Degradation();
  d.views = -1;
  expectBad(d, "views");
  d = Degradation();
  d.views = kMaxViews + 1;
  expectBad(d, "views");
  d = Degradation();
  d.nonuniform = 2.0;
  expectBad(d, "nonuniform");
}

TEST(SyntheticScan, ExactCountForEveryDegradation)
{
  const Centerline c = makeShape(Shape::Tree, 1);
  for (const std::string& name : degradationPresetNames())
    for (const std::size_t n : {0u, 1u, 7u, 1000u})
      EXPECT_EQ(makeScan(c, n, preset(name), 3).size(), n) << name << " n=" << n;
  // Every point an outlier.
  Degradation d;
  d.outliers = 1.0;
  EXPECT_EQ(makeScan(c, 50, d, 3).size(), 50u);
  // Invalid centerline: nothing.
  Centerline bad = c;
  bad.edges.push_back({0, 0});
  EXPECT_TRUE(makeScan(bad, 50, Degradation(), 3).empty());
}

TEST(SyntheticScan, DeterministicAndSeedDependent)
{
  const Centerline c = makeFigure();
  for (const std::string& name : degradationPresetNames()) {
    const Points a = makeScan(c, 3000, preset(name), 5);
    const Points b = makeScan(c, 3000, preset(name), 5);
    const Points other = makeScan(c, 3000, preset(name), 6);
    EXPECT_EQ(a, b) << name;
    EXPECT_NE(sorted(a), sorted(other)) << name;
  }
}

TEST(SyntheticScan, CleanScanIsASurfaceSample)
{
  const Centerline c = makeLadder();
  const Points scan = makeScan(c, 4000, Degradation(), 8);
  EXPECT_EQ(sorted(scan), sorted(sampleTubeSurface(c, 4000, 8)));
  for (const Eigen::Vector3d& p : scan)
    ASSERT_LT(std::abs(tubeClearance(c, p)), 1e-6);
}

TEST(SyntheticScan, NoiseHasTheRequestedSigma)
{
  const Centerline c = makeTorus();
  const double diagonal = tubeBoundingBox(c).diagonal().norm();
  const std::size_t n = 20000;
  const Degradation noisy = preset("noise");
  const double sigma = noisy.noise * diagonal;
  const Points clean = makeScan(c, n, Degradation(), 2);
  const Points scan = makeScan(c, n, noisy, 2);
  ASSERT_EQ(scan.size(), n);
  // The same candidates, each moved: the displacements are N(0, sigma^2) per coordinate.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = scan[i] - clean[i];
    sum += d;
    sum2 += d.cwiseProduct(d);
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(sum[k] / n, 0.0, 5.0 * sigma / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sum2[k] / n), sigma, 0.03 * sigma); // 1% standard error
  }
  // Independently of the clean scan: the spread of the distances to the centerline around
  // the tube radius is sigma (the normal component of the noise; curvature adds ~1%).
  double residual2 = 0.0;
  for (const Eigen::Vector3d& p : scan) {
    const double e = distanceToCenterline(c, p) - 0.2;
    residual2 += e * e;
  }
  EXPECT_NEAR(std::sqrt(residual2 / n), sigma, 0.06 * sigma);
}

TEST(SyntheticScan, OutlierFractionAndBox)
{
  const Centerline c = makeTorus();
  const std::size_t n = 20000;
  const Points scan = makeScan(c, n, preset("outliers"), 4);
  const Eigen::AlignedBox3d box = tubeBoundingBox(c);
  const Eigen::Vector3d lo = box.center() - 0.55 * box.sizes(), hi = box.center() + 0.55 * box.sizes();
  std::size_t off_surface = 0;
  Eigen::AlignedBox3d outlier_box;
  std::vector<std::size_t> octants(8, 0);
  for (const Eigen::Vector3d& p : scan) {
    ASSERT_TRUE((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all());
    if (std::abs(tubeClearance(c, p)) < 1e-7)
      continue;
    ++off_surface;
    outlier_box.extend(p);
    const Eigen::Vector3d q = p - box.center();
    ++octants[(q.x() > 0) + 2 * (q.y() > 0) + 4 * (q.z() > 0)];
  }
  EXPECT_EQ(off_surface, static_cast<std::size_t>(std::llround(0.05 * n)));
  // Uniform in the box enlarged by 10%: they reach its faces and fill its octants evenly.
  EXPECT_TRUE(outlier_box.min().isApprox(lo, 0.05));
  EXPECT_TRUE(outlier_box.max().isApprox(hi, 0.05));
  EXPECT_LT((outlier_box.min() - lo).cwiseAbs().maxCoeff(), 0.03 * box.sizes().maxCoeff());
  EXPECT_LT((outlier_box.max() - hi).cwiseAbs().maxCoeff(), 0.03 * box.sizes().maxCoeff());
  for (const std::size_t k : octants)
    EXPECT_NEAR(static_cast<double>(k), off_surface / 8.0, 5.0 * std::sqrt(off_surface / 8.0));
}

TEST(SyntheticScan, OneViewHidesAboutHalfOfATorus)
{
  const Centerline c = makeTorus();
  const TubeUnion tubes(c);
  std::vector<Eigen::Vector3d> normals;
  const Points surface = sampleTubeSurface(c, 3000, 6, &normals);
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    const std::vector<Eigen::Vector3d> views = scanViewpoints(c, 1, seed);
    ASSERT_EQ(views.size(), 1u);
    EXPECT_FALSE(tubeBoundingBox(c).contains(views[0]));
    std::size_t visible = 0;
    for (std::size_t i = 0; i < surface.size(); ++i) {
      const bool seen = isVisible(tubes, surface[i], normals[i], views[0]);
      visible += seen;
      // Brute force on the capsules, with a 1e-7 band for grazing sight lines.
      const bool faces = normals[i].dot(views[0] - surface[i]) > 0.0;
      const Eigen::Vector3d from = surface[i] + 1e-7 * (views[0] - surface[i]).normalized();
      const double clearance = faces ? sightClearance(c, from, views[0]) : 0.0;
      if (seen) {
        EXPECT_GT(clearance, -1e-7) << "point " << i << " is hidden";
      }
      else if (faces) {
        EXPECT_LT(clearance, 1e-7) << "point " << i << " is in sight";
      }
    }
    const double removed = 1.0 - static_cast<double>(visible) / surface.size();
    EXPECT_GT(removed, 0.4) << "seed " << seed;
    EXPECT_LT(removed, 0.6) << "seed " << seed;
  }
}

TEST(SyntheticScan, MissingScanKeepsOnlyVisiblePoints)
{
  const Centerline c = makeTorus();
  const std::size_t n = 3000;
  for (const int views : {1, 2}) {
    Degradation d;
    d.views = views;
    const Points scan = makeScan(c, n, d, 12);
    ASSERT_EQ(scan.size(), n);
    const std::vector<Eigen::Vector3d> viewpoints = scanViewpoints(c, views, 12);
    ASSERT_EQ(viewpoints.size(), static_cast<std::size_t>(views));
    if (views == 2) { // opposite each other through the centre of the box
      EXPECT_LT((viewpoints[0] + viewpoints[1] - 2.0 * tubeBoundingBox(c).center()).norm(), 1e-9);
    }
    for (const Eigen::Vector3d& p : scan) {
      ASSERT_LT(std::abs(tubeClearance(c, p)), 1e-6);
      // Seen from some viewpoint: facing it and unhidden. On capsules the outward normal
      // points away from the closest point of the axis.
      const Eigen::Vector3d normal = (p - closestAxisPoint(c, p)).normalized();
      bool seen = false;
      for (const Eigen::Vector3d& v : viewpoints) {
        const Eigen::Vector3d from = p + 1e-7 * (v - p).normalized();
        seen = seen || (normal.dot(v - p) > -1e-6 && sightClearance(c, from, v) > -1e-6);
      }
      ASSERT_TRUE(seen);
    }
  }
}

TEST(SyntheticScan, NonuniformDensityVariesTenfold)
{
  // Counts near the eight corners of the cube wireframe, which have the same local shape:
  // along any direction they span at least 1 of the shape's extent of at most 1 + 2 r = 1.1,
  // so at strength 1 their densities differ by up to 20^(1/1.1) > 15.
  const Centerline c = makeCubeWireframe();
  const std::size_t n = 20000;
  for (const double strength : {0.0, 1.0}) {
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      Degradation d;
      d.nonuniform = strength;
      const Points scan = makeScan(c, n, d, seed);
      std::vector<double> counts;
      for (const Eigen::Vector3d& corner : c.nodes)
        counts.push_back(static_cast<double>(std::count_if(
            scan.begin(), scan.end(), [&](const Eigen::Vector3d& p) { return (p - corner).norm() < 0.15; })));
      const double ratio = *std::max_element(counts.begin(), counts.end()) /
                           std::max(1.0, *std::min_element(counts.begin(), counts.end()));
      if (strength == 0.0)
        EXPECT_LT(ratio, 1.5) << "seed " << seed;
      else
        EXPECT_GT(ratio, 8.0) << "seed " << seed;
    }
  }
}
