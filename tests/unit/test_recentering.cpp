/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Re-centering of one node (Section 4.4) on cylinders with known axes: a one-sided scan,
 * full and elliptic tubes, the fallbacks, too few points, bad arguments and determinism.
 * The ends of a re-centred branch: put on its axis, never past the data.
 */
#include <pcl_l1skeleton/recentering/recenter_skeleton.h>
#include <pcl_l1skeleton/recentering/recentering.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace
{
using pcl::l1skeleton::NeighborSearch;
using pcl::l1skeleton::Points;
using pcl::l1skeleton::RecenteredNode;
using pcl::l1skeleton::RecenteringOptions;

constexpr double kPi = 3.14159265358979323846;

/** Reproducible uniform and normal numbers from the raw 64-bit Mersenne Twister output. */
class Random
{
public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  double
  uniform() // in (0, 1]
  {
    return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
  }

  double
  normal() // Box-Muller
  {
    const double radius = std::sqrt(-2.0 * std::log(uniform()));
    return radius * std::cos(2.0 * kPi * uniform());
  }

private:
  std::mt19937_64 engine_;
};

/** The obvious radius search: test every point. Optionally reports the neighbours in
 *  reverse order, to check that the result does not depend on the search order. */
class BruteForceSearch : public NeighborSearch
{
public:
  explicit BruteForceSearch(const Points& points, bool reversed = false)
  : points_(points), reversed_(reversed)
  {}

  void
  radiusSearch(const Eigen::Vector3d& query,
               double radius,
               std::vector<int>& indices,
               std::vector<double>& sqr_distances) const override
  {
    indices.clear();
    sqr_distances.clear();
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double d2 = (points_[i] - query).squaredNorm();
      if (d2 <= radius * radius) {
        indices.push_back(static_cast<int>(i));
        sqr_distances.push_back(d2);
      }
    }
    if (reversed_) {
      std::reverse(indices.begin(), indices.end());
      std::reverse(sqr_distances.begin(), sqr_distances.end());
    }
  }

  /** Sort all points by distance (ties by index) and keep the first k. */
  void
  nearestKSearch(const Eigen::Vector3d& query,
                 int k,
                 std::vector<int>& indices,
                 std::vector<double>& sqr_distances) const override
  {
    std::vector<std::pair<double, int>> all;
    for (std::size_t i = 0; i < points_.size(); ++i)
      all.emplace_back((points_[i] - query).squaredNorm(), static_cast<int>(i));
    std::sort(all.begin(), all.end());
    all.resize(std::min(all.size(), static_cast<std::size_t>(std::max(k, 0))));
    indices.clear();
    sqr_distances.clear();
    for (const auto& [d2, i] : all) {
      indices.push_back(i);
      sqr_distances.push_back(d2);
    }
  }

  std::size_t
  size() const override
  {
    return points_.size();
  }

private:
  const Points& points_;
  bool reversed_;
};

/** A tube around the line origin + s axis with an elliptic cross-section of semi-axes
 *  (ra along e1, rb along e2), e1 and e2 completing axis to an orthonormal frame. */
struct Tube
{
  Eigen::Vector3d origin;
  Eigen::Vector3d axis;
  Eigen::Vector3d e1, e2;
  double ra, rb;

  Tube(const Eigen::Vector3d& o, const Eigen::Vector3d& direction, double a, double b)
  : origin(o), axis(direction.normalized()), ra(a), rb(b)
  {
    e1 = axis.unitOrthogonal();
    e2 = axis.cross(e1);
  }

  Eigen::Vector3d
  surface(double s, double theta) const
  {
    return origin + s * axis + ra * std::cos(theta) * e1 + rb * std::sin(theta) * e2;
  }

  /** Distance of p to the axis line. */
  double
  axisDistance(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = p - origin;
    return (d - d.dot(axis) * axis).norm();
  }
};

/** count random surface points with s in [-half_length, half_length] and theta in
 *  [theta0, theta1], plus isotropic Gaussian noise. */
Points
sampleTube(const Tube& tube,
           double half_length,
           double theta0,
           double theta1,
           int count,
           double noise,
           std::uint64_t seed)
{
  Random random(seed);
  Points points;
  for (int i = 0; i < count; ++i) {
    const double s = half_length * (2.0 * random.uniform() - 1.0);
    const double theta = theta0 + (theta1 - theta0) * random.uniform();
    points.push_back(tube.surface(s, theta) +
                     noise * Eigen::Vector3d(random.normal(), random.normal(), random.normal()));
  }
  return points;
}

/** count scanner outliers, uniform in the cube of the given half side around center. */
void
addOutliers(Points& cloud,
            const Eigen::Vector3d& center,
            double half_side,
            int count,
            std::uint64_t seed)
{
  Random random(seed);
  for (int i = 0; i < count; ++i)
    cloud.push_back(center + half_side * Eigen::Vector3d(2.0 * random.uniform() - 1.0,
                                                         2.0 * random.uniform() - 1.0,
                                                         2.0 * random.uniform() - 1.0));
}

/** Points on a regular (s, theta) grid; with a multiple of 4 angles the cross-section is
 *  symmetric under both reflections of the ellipse. */
Points
gridTube(const Tube& tube, double half_length, int rings, int angles)
{
  Points points;
  for (int i = 0; i < rings; ++i) {
    const double s = -half_length + 2.0 * half_length * (i + 0.5) / rings;
    for (int k = 0; k < angles; ++k)
      points.push_back(tube.surface(s, 2.0 * kPi * k / angles));
  }
  return points;
}

/** The brute-force cross-section: the points within the search ball and the slab of the
 *  plane through x normal to t, projected onto that plane, relative to x. */
std::vector<Eigen::Vector3d>
crossSection(const Points& cloud,
             const Eigen::Vector3d& x,
             const Eigen::Vector3d& t,
             double h,
             const RecenteringOptions& options)
{
  std::vector<Eigen::Vector3d> section;
  for (const Eigen::Vector3d& p : cloud) {
    const Eigen::Vector3d d = p - x;
    if (d.norm() <= options.search_ratio * h && std::abs(d.dot(t)) < options.slab_ratio * h)
      section.push_back(d - d.dot(t) * t); // projected onto the plane, relative to x
  }
  return section;
}

double
medianInPlaneDistance(const std::vector<Eigen::Vector3d>& section)
{
  std::vector<double> d;
  for (const Eigen::Vector3d& p : section)
    d.push_back(p.norm());
  if (d.empty())
    return 0.0;
  std::sort(d.begin(), d.end());
  const std::size_t n = d.size();
  return n % 2 == 1 ? d[n / 2] : 0.5 * (d[n / 2 - 1] + d[n / 2]);
}

TEST(Recentering, OneSidedScanIsPulledOntoTheAxis)
{
  // A single scanner view sees the half of the tube facing it; the contraction leaves the
  // node off-centre towards the visible side. Noise 1% of r.
  const double r = 0.37;
  const Tube tube(Eigen::Vector3d(1.0, -2.0, 0.5), Eigen::Vector3d(0.3, 1.0, 0.2), r, r);
  const Points cloud = sampleTube(tube, 2.0 * r, -0.5 * kPi, 0.5 * kPi, 3000, 0.01 * r, 11);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x = tube.origin + 0.6 * r * tube.e1; // off-centre towards the scanner
  for (const double h : {r, 1.5 * r}) {
    const RecenteredNode node = pcl::l1skeleton::recenterNode(x, tube.axis, h, cloud, search);
    SCOPED_TRACE(::testing::Message() << "h = " << h / r << " r");
    EXPECT_TRUE(node.moved);
    EXPECT_LT(tube.axisDistance(node.position), 0.05 * r);
    EXPECT_NEAR(node.radius, r, 0.05 * r);
    // The node moves within its plane P_x only.
    EXPECT_NEAR((node.position - x).dot(tube.axis), 0.0, 1e-9 * r);
  }
}

TEST(Recentering, OutliersInTheSectionAreTrimmedBeforeTheFit)
{
  // The one-sided scan again, with 8% noise and scanner outliers spread uniformly around
  // the node: the few in the slab lie up to 2 h from the circle and push the RMS of the
  // whole section past max_rms_ratio, so without trimming nothing is accepted. Trimmed at
  // 3 robust standard deviations, the tube's own arc fixes the centre.
  const double r = 0.8;
  const Tube tube(Eigen::Vector3d(0.5, 0.2, -1.0), Eigen::Vector3d(0.2, -0.3, 1.0), r, r);
  Points cloud = sampleTube(tube, 2.0 * r, -0.5 * kPi, 0.5 * kPi, 3000, 0.08 * r, 23);
  addOutliers(cloud, tube.origin, 2.0 * r, 300, 29);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x = tube.origin + 0.6 * r * tube.e1;
  RecenteringOptions untrimmed;
  untrimmed.trim_factor = 0.0;
  untrimmed.max_noisy_rms_ratio = 0.0;
  const RecenteredNode plain =
      pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, search, untrimmed);
  EXPECT_FALSE(plain.moved);
  // The loose test of a noisy tube (max_noisy_rms_ratio) takes the untrimmed circle here:
  // the few outliers in the slab leave it pinned and without lack of fit.
  RecenteringOptions loose;
  loose.trim_factor = 0.0;
  const RecenteredNode loose_node =
      pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, search, loose);
  EXPECT_TRUE(loose_node.moved);
  EXPECT_LT(tube.axisDistance(loose_node.position), 0.05 * r);
  const RecenteredNode node = pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, search);
  EXPECT_TRUE(node.moved);
  EXPECT_LT(tube.axisDistance(node.position), 0.05 * r);
  EXPECT_NEAR(node.radius, r, 0.05 * r);
}

TEST(Recentering, ATrimmedFitWithAnUndeterminedCentreIsRefused)
{
  // A thin rod seen from one side with noise of 15% of its radius and scanner outliers: the
  // trimmed circle passes the RMS test only by growing half as large again, and its centre
  // is not pinned by the arc. With the centre test off, the node moves to that circle's
  // centre (no nearer the axis than it was); with it, it stays.
  const double r = 0.05;
  const Tube tube(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, 0.2, -0.1), r, r);
  Points cloud = sampleTube(tube, 4.0 * r, -0.5 * kPi, 0.5 * kPi, 600, 0.15 * r, 31);
  addOutliers(cloud, tube.origin, 3.0 * r, 60, 37);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x = tube.origin + 0.6 * r * tube.e1;
  const double h = 2.0 * r;
  RecenteringOptions unguarded;
  unguarded.max_center_std_ratio = std::numeric_limits<double>::infinity();
  const RecenteredNode loose =
      pcl::l1skeleton::recenterNode(x, tube.axis, h, cloud, search, unguarded);
  EXPECT_TRUE(loose.moved);
  EXPECT_GT(loose.radius, 1.3 * r);
  EXPECT_GT(tube.axisDistance(loose.position), 0.5 * r);
  const RecenteredNode node = pcl::l1skeleton::recenterNode(x, tube.axis, h, cloud, search);
  EXPECT_FALSE(node.moved);
  EXPECT_EQ(node.position, x);
}

TEST(Recentering, ANoisyTubeIsReCentredByItsLooseCircle)
{
  // A thin tube seen all round, with noise of a quarter of its radius (what a scanner's
  // noise, a fixed fraction of the scan, is on its thinnest parts): every fit's RMS is
  // above max_rms_ratio. Its circle is pinned by the whole rim and has no lack of fit,
  // so the loose test takes it; turned off, the node stays where the contraction left it.
  const double r = 0.1;
  const Tube tube(Eigen::Vector3d(0.2, 0.1, 0.0), Eigen::Vector3d(0.1, 1.0, 0.3), r, r);
  const Points cloud = sampleTube(tube, 4.0 * r, 0.0, 2.0 * kPi, 2000, 0.25 * r, 43);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x = tube.origin + 0.5 * r * tube.e1;
  const double h = 1.5 * r;
  RecenteringOptions strict;
  strict.max_noisy_rms_ratio = 0.0;
  const RecenteredNode kept = pcl::l1skeleton::recenterNode(x, tube.axis, h, cloud, search, strict);
  EXPECT_FALSE(kept.moved);
  const RecenteredNode node = pcl::l1skeleton::recenterNode(x, tube.axis, h, cloud, search);
  EXPECT_TRUE(node.moved);
  EXPECT_LT(tube.axisDistance(node.position), 0.1 * r);
  EXPECT_NEAR(node.radius, r, 0.1 * r);
}

TEST(Recentering, ALooseCircleRoundTwoTubesIsRefusedByItsLackOfFit)
{
  // Two noisy tubes side by side, their axes 2 radii apart (touching), and a node between
  // them: the section holds both rims, and one circle round them fits loosely. With the
  // RMS and centre tests of the loose fit opened wide, the lack of fit alone refuses that
  // circle: its residuals run in sectors (inside the pair in some, outside in others).
  // Without it, the node moves to the circle's centre, off both axes.
  const double r = 0.1;
  const Eigen::Vector3d axis(0.0, 0.0, 1.0);
  const Tube left(Eigen::Vector3d(-1.0 * r, 0.0, 0.0), axis, r, r);
  const Tube right(Eigen::Vector3d(1.0 * r, 0.0, 0.0), axis, r, r);
  Points cloud = sampleTube(left, 4.0 * r, 0.0, 2.0 * kPi, 2000, 0.1 * r, 47);
  const Points more = sampleTube(right, 4.0 * r, 0.0, 2.0 * kPi, 2000, 0.1 * r, 53);
  cloud.insert(cloud.end(), more.begin(), more.end());
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x(0.0, 0.3 * r, 0.0);
  const double h = 2.0 * r;
  RecenteringOptions wide;
  wide.max_noisy_rms_ratio = 1.0;
  wide.max_center_std_ratio = std::numeric_limits<double>::infinity();
  RecenteringOptions no_lack_of_fit = wide;
  no_lack_of_fit.max_lack_of_fit = std::numeric_limits<double>::infinity();
  const RecenteredNode loose =
      pcl::l1skeleton::recenterNode(x, axis, h, cloud, search, no_lack_of_fit);
  EXPECT_TRUE(loose.moved);
  EXPECT_GT(std::min(left.axisDistance(loose.position), right.axisDistance(loose.position)), 0.5 * r);
  const RecenteredNode node = pcl::l1skeleton::recenterNode(x, axis, h, cloud, search, wide);
  EXPECT_FALSE(node.moved);
  EXPECT_EQ(node.position, x);
}

TEST(Recentering, ToleratesAnInexactTangent)
{
  // The branch direction comes from the skeleton and is off by 10 degrees: the plane cuts
  // an ellipse of axes r / cos(10 deg) and r centred on the axis, smeared by the slab
  // (points at distance d from P_x project shifted by d tan(10 deg) <= 0.044 h).
  const double r = 1.0;
  const Tube tube(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 1.0), r, r);
  const Points cloud = sampleTube(tube, 2.0 * r, -0.5 * kPi, 0.5 * kPi, 3000, 0.01 * r, 17);
  const BruteForceSearch search(cloud);
  const double tilt = 10.0 * kPi / 180.0;
  for (const Eigen::Vector3d& across : {tube.e1, tube.e2}) {
    const Eigen::Vector3d tangent = std::cos(tilt) * tube.axis + std::sin(tilt) * across;
    const Eigen::Vector3d x = tube.origin + 0.6 * r * tube.e1;
    const RecenteredNode node = pcl::l1skeleton::recenterNode(x, tangent, r, cloud, search);
    EXPECT_TRUE(node.moved);
    EXPECT_LT(tube.axisDistance(node.position), 0.05 * r);
    EXPECT_NEAR(node.radius, r / std::sqrt(std::cos(tilt)), 0.05 * r);
  }
}

TEST(Recentering, CentredNodeOfAFullTubeStaysPut)
{
  // Noise sigma = 1% of r on about 250 section points: the fitted centre scatters by
  // about sigma sqrt(2 / 250) < 0.001 r; allow 0.01 r.
  const double r = 2.5;
  const Tube tube(Eigen::Vector3d(-4.0, 3.0, 10.0), Eigen::Vector3d(-1.0, 0.4, 0.7), r, r);
  const Points cloud = sampleTube(tube, 2.0 * r, 0.0, 2.0 * kPi, 2000, 0.01 * r, 5);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x = tube.origin + 0.5 * r * tube.axis;
  const RecenteredNode node = pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, search);
  EXPECT_TRUE(node.moved);
  EXPECT_LT((node.position - x).norm(), 0.01 * r);
  EXPECT_NEAR(node.radius, r, 0.01 * r);
}

TEST(Recentering, EllipticTubeGivesTheGeometricMeanRadius)
{
  // Exact points and the exact tangent: every section point lies on the ellipse, so the
  // fit is exact.
  const double ra = 1.5, rb = 1.0;
  const Tube tube(Eigen::Vector3d(0.2, 0.1, -0.3), Eigen::Vector3d(0.0, 0.6, 0.8), ra, rb);
  const Points cloud = sampleTube(tube, 2.0 * ra, 0.0, 2.0 * kPi, 3000, 0.0, 3);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x = tube.origin + 0.3 * tube.e1 - 0.2 * tube.e2;
  const RecenteredNode node = pcl::l1skeleton::recenterNode(x, tube.axis, ra, cloud, search);
  EXPECT_TRUE(node.moved);
  EXPECT_LT(tube.axisDistance(node.position), 1e-6);
  EXPECT_NEAR(node.radius, std::sqrt(ra * rb), 1e-6);
}

TEST(Recentering, TheEllipseIsFittedOnlyWhereTheCircleNearlyFits)
{
  // An exact elliptic tube of axis ratio 2.5 (within max_axis_ratio): its section's best
  // circle misses by more than max_ellipse_circle_rms_ratio of its radius, so by default the
  // ellipse is not even fitted and the node does not get the ellipse's centre and radius;
  // without the gate the ellipse is fitted and taken, exactly.
  const double ra = 2.5, rb = 1.0;
  const Tube tube(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0), ra, rb);
  const Points cloud = gridTube(tube, 2.0, 20, 64);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x = tube.origin + 0.2 * tube.e1 + 0.1 * tube.e2;
  RecenteringOptions gated;
  const std::vector<Eigen::Vector3d> section = crossSection(cloud, x, tube.axis, ra, gated);
  ASSERT_GE(section.size(), 64u);
  // The scenario: the section's best circle (centred on the axis by the grid's symmetry,
  // of the mean distance to it) misses by more than the gate.
  double mean_radius = 0.0, squares = 0.0;
  for (const Eigen::Vector3d& p : section)
    mean_radius += tube.axisDistance(x + p);
  mean_radius /= static_cast<double>(section.size());
  for (const Eigen::Vector3d& p : section)
    squares += std::pow(tube.axisDistance(x + p) - mean_radius, 2);
  ASSERT_GT(std::sqrt(squares / static_cast<double>(section.size())),
            gated.max_ellipse_circle_rms_ratio * mean_radius);
  const RecenteredNode by_default =
      pcl::l1skeleton::recenterNode(x, tube.axis, ra, cloud, search, gated);
  EXPECT_GT(std::abs(by_default.radius - std::sqrt(ra * rb)), 0.05);
  RecenteringOptions ungated;
  ungated.max_ellipse_circle_rms_ratio = std::numeric_limits<double>::infinity();
  const RecenteredNode node =
      pcl::l1skeleton::recenterNode(x, tube.axis, ra, cloud, search, ungated);
  EXPECT_TRUE(node.moved);
  EXPECT_LT(tube.axisDistance(node.position), 1e-6);
  EXPECT_NEAR(node.radius, std::sqrt(ra * rb), 1e-6);
}

TEST(Recentering, FallsBackToTheCircleWhenTheEllipseIsRejected)
{
  // An elliptic tube with the axis ratio capped below its own: the ellipse is refused and
  // the circle taken. The grid makes the section symmetric under both reflections, so the
  // best circle is centred on the axis and its radius is the mean distance to the axis.
  const double ra = 1.5, rb = 1.0;
  const Tube tube(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0), ra, rb);
  const Points cloud = gridTube(tube, 2.0, 20, 64);
  const BruteForceSearch search(cloud);
  RecenteringOptions options;
  options.max_axis_ratio = 1.2;
  options.max_rms_ratio = 0.5; // a circle fits this ellipse only roughly
  const Eigen::Vector3d x = tube.origin + 0.2 * tube.e1 + 0.1 * tube.e2;
  const RecenteredNode node =
      pcl::l1skeleton::recenterNode(x, tube.axis, ra, cloud, search, options);
  const std::vector<Eigen::Vector3d> section = crossSection(cloud, x, tube.axis, ra, options);
  ASSERT_GE(section.size(), 64u);
  double mean_radius = 0.0;
  for (const Eigen::Vector3d& p : section)
    mean_radius += tube.axisDistance(x + p);
  mean_radius /= static_cast<double>(section.size());
  EXPECT_TRUE(node.moved);
  EXPECT_LT(tube.axisDistance(node.position), 1e-6);
  EXPECT_NEAR(node.radius, mean_radius, 1e-6);
  EXPECT_GT(std::abs(node.radius - std::sqrt(ra * rb)), 0.01); // not the ellipse's radius
}

TEST(Recentering, KeepsTheNodeWhenEveryFitIsRejected)
{
  // The true centre is 0.6 r away but only 0.1 h of movement is allowed.
  const double r = 1.0;
  const Tube tube(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 1.0), r, r);
  const Points cloud = sampleTube(tube, 2.0, -0.5 * kPi, 0.5 * kPi, 2000, 0.0, 8);
  const BruteForceSearch search(cloud);
  RecenteringOptions options;
  options.max_shift_ratio = 0.1;
  const Eigen::Vector3d x = tube.origin + 0.6 * r * tube.e1;
  const RecenteredNode node =
      pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, search, options);
  EXPECT_FALSE(node.moved);
  EXPECT_EQ(node.position, x);
  EXPECT_NEAR(node.radius,
              medianInPlaneDistance(crossSection(cloud, x, tube.axis, r, options)),
              1e-12);
}

TEST(Recentering, TooFewPointsLeaveTheNodeUnchanged)
{
  const double r = 1.0;
  const Tube tube(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.0, 1.0, 0.0), r, r);
  // 8 exact points on one ring: enough for a fit, fewer than min_points (12).
  const Points cloud = gridTube(tube, 0.01, 1, 8);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x = tube.origin + 0.3 * tube.e1;
  const RecenteringOptions options;
  const RecenteredNode node = pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, search);
  EXPECT_FALSE(node.moved);
  EXPECT_EQ(node.position, x);
  EXPECT_NEAR(node.radius,
              medianInPlaneDistance(crossSection(cloud, x, tube.axis, r, options)),
              1e-12);
  EXPECT_GT(node.radius, 0.0);

  // No points at all: radius 0.
  const Points empty;
  const BruteForceSearch no_search(empty);
  const RecenteredNode lone = pcl::l1skeleton::recenterNode(x, tube.axis, r, empty, no_search);
  EXPECT_FALSE(lone.moved);
  EXPECT_EQ(lone.position, x);
  EXPECT_EQ(lone.radius, 0.0);
}

TEST(Recentering, InvalidArgumentsLeaveTheNodeUnchanged)
{
  const Tube tube(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 1.0), 1.0, 1.0);
  const Points cloud = sampleTube(tube, 2.0, 0.0, 2.0 * kPi, 1000, 0.0, 1);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x(0.3, 0.0, 0.0);
  RecenteringOptions bad_slab;
  bad_slab.slab_ratio = 0.0;
  RecenteringOptions bad_points;
  bad_points.min_points = 4;
  RecenteringOptions bad_trim;
  bad_trim.trim_factor = -1.0;
  RecenteringOptions bad_center;
  bad_center.max_center_std_ratio = -0.1;
  RecenteringOptions bad_noisy;
  bad_noisy.max_noisy_rms_ratio = -0.1;
  RecenteringOptions bad_lack_of_fit;
  bad_lack_of_fit.max_lack_of_fit = std::numeric_limits<double>::quiet_NaN();
  RecenteringOptions bad_ellipse_gate;
  bad_ellipse_gate.max_ellipse_circle_rms_ratio = -0.1;
  EXPECT_FALSE(bad_slab.validate().empty());
  EXPECT_FALSE(bad_points.validate().empty());
  EXPECT_FALSE(bad_trim.validate().empty());
  EXPECT_FALSE(bad_center.validate().empty());
  EXPECT_FALSE(bad_noisy.validate().empty());
  EXPECT_FALSE(bad_lack_of_fit.validate().empty());
  EXPECT_FALSE(bad_ellipse_gate.validate().empty());
  EXPECT_TRUE(RecenteringOptions().validate().empty());
  const RecenteredNode nodes[] = {
      pcl::l1skeleton::recenterNode(x, Eigen::Vector3d::Zero(), 1.0, cloud, search),
      pcl::l1skeleton::recenterNode(x, tube.axis, 0.0, cloud, search),
      pcl::l1skeleton::recenterNode(x, tube.axis, std::nan(""), cloud, search),
      pcl::l1skeleton::recenterNode(x, tube.axis, 1.0, cloud, search, bad_slab),
      pcl::l1skeleton::recenterNode(x, tube.axis, 1.0, cloud, search, bad_points)};
  for (const RecenteredNode& node : nodes) {
    EXPECT_FALSE(node.moved);
    EXPECT_EQ(node.position, x);
  }
  // The same call with valid arguments does move it (so the cases above test the checks).
  EXPECT_TRUE(pcl::l1skeleton::recenterNode(x, tube.axis, 1.0, cloud, search).moved);
}

TEST(Recentering, ResultsAreDeterministic)
{
  const double r = 0.8;
  const Tube tube(Eigen::Vector3d(3.0, 1.0, 2.0), Eigen::Vector3d(1.0, 1.0, 1.0), r, 0.7 * r);
  const Points cloud = sampleTube(tube, 2.0 * r, -0.6 * kPi, 0.6 * kPi, 2500, 0.02 * r, 21);
  const BruteForceSearch search(cloud);
  const BruteForceSearch reversed(cloud, true);
  const Eigen::Vector3d x = tube.origin + 0.5 * r * tube.e1;
  const RecenteredNode first = pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, search);
  const RecenteredNode again = pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, search);
  // The neighbours in another order give the same bits: the result does not depend on how
  // the search structure orders its answers.
  const RecenteredNode other = pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, reversed);
  EXPECT_TRUE(first.moved);
  for (const RecenteredNode& node : {again, other}) {
    EXPECT_EQ(node.position, first.position);
    EXPECT_EQ(node.radius, first.radius);
    EXPECT_EQ(node.moved, first.moved);
  }
}

TEST(Recentering, ThinSectionKeepsAnOrderIndependentSubset)
{
  std::vector<int> indices;
  for (int i = 0; i < 5000; ++i)
    indices.push_back((i * 7919) % 5000); // every index once, scrambled
  std::vector<int> shuffled = indices;
  std::reverse(shuffled.begin(), shuffled.end());
  pcl::l1skeleton::thinSection(indices, 256);
  pcl::l1skeleton::thinSection(shuffled, 256);
  ASSERT_EQ(indices.size(), 256u);
  EXPECT_EQ(indices, shuffled);
  EXPECT_TRUE(std::is_sorted(indices.begin(), indices.end()));
  EXPECT_TRUE(std::adjacent_find(indices.begin(), indices.end()) == indices.end());
  // Spread over the whole range, as a random draw: each tenth of it holds 10% +- 5%.
  for (int tenth = 0; tenth < 10; ++tenth) {
    const auto count = std::count_if(indices.begin(), indices.end(), [&](int i) {
      return i / 500 == tenth;
    });
    EXPECT_NEAR(static_cast<double>(count), 25.6, 12.8) << "tenth " << tenth;
  }
  // At most max_points: only sorted.
  std::vector<int> few = {9, 3, 7};
  pcl::l1skeleton::thinSection(few, 3);
  EXPECT_EQ(few, (std::vector<int>{3, 7, 9}));
}

TEST(Recentering, ADenseSectionIsThinnedWithoutLosingTheCentre)
{
  // 60,000 points on a half-seen noisy tube: about 7,500 in the section at h = r. The
  // default fit uses 256 of them; the centre agrees with the fit to all of them.
  const double r = 0.5;
  const Tube tube(Eigen::Vector3d(0.2, 0.1, -0.3), Eigen::Vector3d(0.0, 1.0, 0.3), r, r);
  const Points cloud = sampleTube(tube, 2.0 * r, -0.6 * kPi, 0.6 * kPi, 60000, 0.01 * r, 5);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x = tube.origin + 0.5 * r * tube.e1;
  ASSERT_GT(crossSection(cloud, x, tube.axis, r, RecenteringOptions()).size(), 5000u);
  RecenteringOptions all;
  all.max_points = 1 << 30;
  const RecenteredNode thinned = pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, search);
  const RecenteredNode full = pcl::l1skeleton::recenterNode(x, tube.axis, r, cloud, search, all);
  ASSERT_TRUE(thinned.moved);
  ASSERT_TRUE(full.moved);
  EXPECT_LT(tube.axisDistance(thinned.position), 0.02 * r);
  EXPECT_LT((thinned.position - full.position).norm(), 0.02 * r);
  EXPECT_NEAR(thinned.radius, full.radius, 0.02 * r);
  RecenteringOptions bad;
  bad.max_points = bad.min_points - 1;
  EXPECT_FALSE(bad.validate().empty());
}

// An open tube of radius 0.1 along z from 0 to 1: rings of 32 points every 0.02. A branch
// on its axis (nodes at z = 0.6, 0.7, 0.8) and a free end at `tip` after the last.
struct TubeEnd
{
  Points points;
  pcl::l1skeleton::Graph graph;
  std::vector<double> radius;
};

TubeEnd
openTubeWithTip(const Eigen::Vector3d& tip)
{
  TubeEnd t;
  for (int ring = 0; ring <= 50; ++ring)
    for (int k = 0; k < 32; ++k) {
      const double angle = 2.0 * kPi * (k + 0.5 * (ring % 2)) / 32.0;
      t.points.emplace_back(0.1 * std::cos(angle), 0.1 * std::sin(angle), 0.02 * ring);
    }
  t.graph.nodes = {{0, 0, 0.6}, {0, 0, 0.7}, {0, 0, 0.8}, tip};
  t.graph.edges = {{0, 1}, {1, 2}, {2, 3}};
  t.radius.assign(4, 0.1);
  return t;
}

/** A thin rod as a fully degraded scan shows it: seen from one side, with noise of an eighth
 *  of its radius, beside a flat structure whose scanner outliers (uniform in its flat
 *  bounding box) lie in a band through the rod's own plane; and a chain of skeleton nodes
 *  along it, off-centre towards the seen side as the contraction leaves them. */
struct DegradedRod
{
  double r = 0.05;
  Tube tube{Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0), 0.05, 0.05};
  Points points;
  pcl::l1skeleton::Graph graph;
  std::vector<double> radius;

  DegradedRod()
  {
    points = sampleTube(tube, 0.5, -0.5 * kPi, 0.5 * kPi, 3000, r / 8.0, 41);
    Random random(43);
    for (int i = 0; i < 600; ++i) // the band: 20 r wide along e2, 2 r thick along e1
      points.push_back(tube.origin + (random.uniform() - 0.5) * tube.axis +
                       10.0 * r * (2.0 * random.uniform() - 1.0) * tube.e2 +
                       r * (2.0 * random.uniform() - 1.0) * tube.e1);
    for (int k = 0; k <= 30; ++k)
      graph.nodes.push_back(tube.origin + (-0.3 + 0.02 * k) * tube.axis + 0.6 * r * tube.e1);
    for (int k = 0; k < 30; ++k)
      graph.edges.push_back({k, k + 1});
    radius.assign(graph.nodes.size(), 0.6 * r); // a local radius measured off-centre
  }

  /** Median distance of the interior nodes to the axis, over r. */
  double
  medianAxisDistance() const
  {
    std::vector<double> d;
    for (std::size_t v = 1; v + 1 < graph.nodes.size(); ++v)
      d.push_back(tube.axisDistance(graph.nodes[v]) / r);
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    return d[d.size() / 2];
  }
};

TEST(RecenterSkeleton, AThinRodsSectionsFollowItsRadiusNotALargerFloor)
{
  // The sections of a thin rod are fitted within 2 max(min_scale, 1.5 radius) of each node.
  // With min_scale at the rod's own scale (the skeletonizer passes h0 / 2, here 1.5 r) the
  // arcs are re-centred. A floor of 3 r, the skeletonizer's h0 before, took in the band of
  // outliers up to 6 r away: the fits were pulled or refused, and the nodes stayed at 0.6 r
  // (on the 20K ladder and helix with every defect: centring 0.76 and 0.61 of the radius).
  DegradedRod rod;
  const BruteForceSearch search(rod.points);
  ASSERT_NEAR(rod.medianAxisDistance(), 0.6, 1e-9);
  const int moved = pcl::l1skeleton::recenterSkeleton(rod.graph, rod.radius, rod.points, search,
                                                      1.5 * rod.r, RecenteringOptions{}, 1);
  EXPECT_GE(moved, 20);
  EXPECT_LT(rod.medianAxisDistance(), 0.2);
}

TEST(Recentering, ARefusedFitStillReportsTheRadiusOfItsSection)
{
  // A node 0.9 r off the axis of a tube seen from one side, fitted at a scale of 0.6 r: the
  // circle is right, but its centre is farther than the scale lets a node move, so the fit
  // is refused; section_radius still measures the tube. No section: 0.
  const double r = 0.2;
  const Tube tube(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 1.0, 0.0), r, r);
  const Points cloud = sampleTube(tube, 2.0 * r, -0.5 * kPi, 0.5 * kPi, 3000, 0.0, 67);
  const BruteForceSearch search(cloud);
  const Eigen::Vector3d x = tube.origin + 0.9 * r * tube.e1;
  const RecenteredNode refused = pcl::l1skeleton::recenterNode(x, tube.axis, 0.6 * r, cloud, search);
  EXPECT_FALSE(refused.moved);
  EXPECT_EQ(refused.position, x);
  EXPECT_NEAR(refused.section_radius, r, 0.02 * r);
  const RecenteredNode taken = pcl::l1skeleton::recenterNode(x, tube.axis, 1.5 * r, cloud, search);
  EXPECT_TRUE(taken.moved);
  EXPECT_NEAR(taken.section_radius, r, 0.02 * r);
  const RecenteredNode empty =
      pcl::l1skeleton::recenterNode(x + 10.0 * tube.e2, tube.axis, 0.6 * r, cloud, search);
  EXPECT_EQ(empty.section_radius, 0.0);
}

/** A branch of 21 nodes 0.2 apart along a tube's axis (x from -2 to 2), laid 0.9 radii off
 *  it towards e1, the side a one-sided sampleTube sees: where the contraction leaves it. */
pcl::l1skeleton::Graph
seenSideChain(const Tube& tube)
{
  pcl::l1skeleton::Graph g;
  for (int k = 0; k <= 20; ++k)
    g.nodes.push_back(tube.origin + (-2.0 + 0.2 * k) * tube.axis + 0.9 * tube.ra * tube.e1);
  for (int k = 0; k < 20; ++k)
    g.edges.push_back({k, k + 1});
  return g;
}

TEST(RecenterSkeleton, ANodeOnTheSeenSideIsFittedAgainAtTheScaleOfItsSection)
{
  // A tube seen from one side, its branch laid 0.9 r off the axis on the seen side, with the
  // radius the contraction measures there (0.2 r, far below the tube's): at that scale (the
  // floor, 0.6 r) every centre is too far to take. The circle of each section gives the
  // tube's radius, and the fit at its scale takes the centre.
  const double r = 0.2;
  const Tube tube(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.0, 0.0), r, r);
  const Points cloud = sampleTube(tube, 15.0 * r, -0.5 * kPi, 0.5 * kPi, 12000, 0.01 * r, 71);
  const BruteForceSearch search(cloud);
  pcl::l1skeleton::Graph g = seenSideChain(tube);
  std::vector<double> radius(g.nodes.size(), 0.2 * r);
  const int moved =
      pcl::l1skeleton::recenterSkeleton(g, radius, cloud, search, 0.6 * r, RecenteringOptions{}, 1);
  EXPECT_EQ(moved, 19); // every interior node
  for (int v = 1; v < 20; ++v) {
    EXPECT_LT(tube.axisDistance(g.nodes[static_cast<std::size_t>(v)]), 0.05 * r) << "node " << v;
    EXPECT_NEAR(radius[static_cast<std::size_t>(v)], r, 0.05 * r) << "node " << v;
  }
}

/** A search over two clouds: windows up to switch_radius see the points of `near`, wider
 *  ones the points of `far`, as when a wider window reaches another tube. Indices are into
 *  their concatenation, near first. */
class TwoWindowSearch : public NeighborSearch
{
public:
  TwoWindowSearch(const Points& near, const Points& far, const Points& both, double switch_radius)
  : near_(near), far_(far), both_(both), offset_(static_cast<int>(near.size())), switch_radius_(switch_radius)
  {}

  void
  radiusSearch(const Eigen::Vector3d& query,
               double radius,
               std::vector<int>& indices,
               std::vector<double>& sqr_distances) const override
  {
    if (radius <= switch_radius_) {
      near_.radiusSearch(query, radius, indices, sqr_distances);
      return;
    }
    far_.radiusSearch(query, radius, indices, sqr_distances);
    for (int& index : indices)
      index += offset_;
  }

  void
  nearestKSearch(const Eigen::Vector3d& query,
                 int k,
                 std::vector<int>& indices,
                 std::vector<double>& sqr_distances) const override
  {
    both_.nearestKSearch(query, k, indices, sqr_distances);
  }

  std::size_t
  size() const override
  {
    return both_.size();
  }

private:
  BruteForceSearch near_, far_, both_;
  int offset_;
  double switch_radius_;
};

TEST(RecenterSkeleton, TheSecondFitMustFindTheSameCircle)
{
  // The branch of ANodeOnTheSeenSide... on a one-sided tube of radius r = 0.2, but the
  // window of the second fit (at 1.5 r: 0.6 wide) sees another, full tube whose axis lies
  // 0.1 from the nodes. Its circle passes every test; of radius 2 r it is another tube and
  // the nodes stay where they are; of radius 1.1 r it is taken as the same circle.
  const double r = 0.2;
  const Tube seen(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.0, 0.0), r, r);
  for (const double other_radius : {2.0 * r, 1.1 * r}) {
    const Points near = sampleTube(seen, 15.0 * r, -0.5 * kPi, 0.5 * kPi, 12000, 0.0, 71);
    const Eigen::Vector3d other_axis = 0.9 * r * seen.e1 + 0.1 * seen.e2;
    const Tube other(other_axis, seen.axis, other_radius, other_radius);
    const Points far = sampleTube(other, 15.0 * r, 0.0, 2.0 * kPi, 12000, 0.0, 73);
    Points cloud = near;
    cloud.insert(cloud.end(), far.begin(), far.end());
    const TwoWindowSearch search(near, far, cloud, 0.3);
    pcl::l1skeleton::Graph g = seenSideChain(seen);
    std::vector<double> radius(g.nodes.size(), 0.2 * r);
    const int moved =
        pcl::l1skeleton::recenterSkeleton(g, radius, cloud, search, 0.6 * r, RecenteringOptions{}, 1);
    SCOPED_TRACE(::testing::Message() << "other tube's radius " << other_radius / r << " r");
    if (other_radius > 1.25 * r) {
      EXPECT_EQ(moved, 0);
      for (int v = 1; v < 20; ++v) // still by the seen surface (the ends' alignment and the
                                     // smoothing move nodes by a thousandth)
        EXPECT_NEAR(seen.axisDistance(g.nodes[static_cast<std::size_t>(v)]), 0.9 * r, 0.01 * r) << "node " << v;
    }
    else {
      EXPECT_EQ(moved, 19);
      for (int v = 1; v < 20; ++v)
        EXPECT_LT(other.axisDistance(g.nodes[static_cast<std::size_t>(v)]), 0.05 * r) << "node " << v;
    }
  }
}

TEST(RecenterSkeleton, NoLooseFitWhereASectionsWindowHoldsAJunction)
{
  // A noisy tube (noise a quarter of its radius: only the loose fit of a noisy tube takes
  // its sections), its branch laid half a radius off the axis, with a side branch leaving
  // node 5: a junction. Sections within 2 * 1.5 r of it would cut the side branch's tube in
  // a real scan, so there the loose fit is not used and the nodes stay off the axis;
  // farther along, they are re-centred.
  const double r = 0.1;
  const Tube tube(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.0, 0.0), r, r);
  const Points cloud = sampleTube(tube, 30.0 * r, 0.0, 2.0 * kPi, 12000, 0.25 * r, 59);
  const BruteForceSearch search(cloud);
  pcl::l1skeleton::Graph g;
  for (int k = 0; k <= 40; ++k)
    g.nodes.push_back(Eigen::Vector3d(-2.0 + 0.1 * k, 0.0, 0.0) + 0.5 * r * tube.e1);
  for (int k = 0; k < 40; ++k)
    g.edges.push_back({k, k + 1});
  g.nodes.push_back(g.nodes[5] + Eigen::Vector3d(0.0, 0.0, 0.3));
  g.edges.push_back({5, 41});
  std::vector<double> radius(g.nodes.size(), r);
  pcl::l1skeleton::recenterSkeleton(g, radius, cloud, search, 1.5 * r, RecenteringOptions{}, 1);
  // Nodes 3-7 lie within 0.3 of the junction (node 5 itself is not fitted).
  for (const int v : {4, 6})
    EXPECT_GT(tube.axisDistance(g.nodes[static_cast<std::size_t>(v)]), 0.4 * r) << "node " << v;
  for (const int v : {15, 20, 25, 30})
    EXPECT_LT(tube.axisDistance(g.nodes[static_cast<std::size_t>(v)]), 0.15 * r) << "node " << v;
}

TEST(AlignTips, AHookedTipPastAnOpenEndGoesOntoTheAxisInsideTheData)
{
  // The tip hooks 0.07 off the axis and lies 0.05 past the rim at z = 1.
  TubeEnd t = openTubeWithTip({0.07, 0.0, 1.05});
  const BruteForceSearch search(t.points);
  EXPECT_EQ(pcl::l1skeleton::alignTipsWithBranches(t.graph, t.radius, t.points, search), 1);
  const Eigen::Vector3d& tip = t.graph.nodes[3];
  EXPECT_NEAR(tip.x(), 0.0, 1e-12);
  EXPECT_NEAR(tip.y(), 0.0, 1e-12);
  // The points reach z = 1 along the axis; the mean of their last quarter radius (the rings
  // at 1.0 and 0.98) is 0.99.
  EXPECT_NEAR(tip.z(), 0.99, 1e-12);
}

TEST(AlignTips, ATipWithinTheDataKeepsItsDistanceAlongTheAxis)
{
  TubeEnd t = openTubeWithTip({0.05, -0.03, 0.9});
  const BruteForceSearch search(t.points);
  EXPECT_EQ(pcl::l1skeleton::alignTipsWithBranches(t.graph, t.radius, t.points, search), 1);
  EXPECT_NEAR((t.graph.nodes[3] - Eigen::Vector3d(0.0, 0.0, 0.9)).norm(), 0.0, 1e-12);
  // The branch itself does not move.
  EXPECT_EQ(t.graph.nodes[2], Eigen::Vector3d(0.0, 0.0, 0.8));
}

TEST(AlignTips, EndsBehindTheirBranchAtAJunctionOrWithoutDataAheadStay)
{
  // A tip that folds back behind its neighbour has no direction to follow.
  TubeEnd back = openTubeWithTip({0.05, 0.0, 0.75});
  const BruteForceSearch search(back.points);
  EXPECT_EQ(pcl::l1skeleton::alignTipsWithBranches(back.graph, back.radius, back.points, search), 0);
  EXPECT_EQ(back.graph.nodes[3], Eigen::Vector3d(0.05, 0.0, 0.75));
  // An end hanging off a junction (node 2 gets a second branch) has no branch axis.
  TubeEnd fork = openTubeWithTip({0.07, 0.0, 0.9});
  fork.graph.nodes.emplace_back(0.0, 0.3, 0.8);
  fork.graph.edges.push_back({2, 4});
  fork.radius.push_back(0.1);
  EXPECT_EQ(pcl::l1skeleton::alignTipsWithBranches(fork.graph, fork.radius, fork.points, search), 0);
  EXPECT_EQ(fork.graph.nodes[3], Eigen::Vector3d(0.07, 0.0, 0.9));
  // With no input point ahead of its neighbour, nothing bounds the tip: it does not fall
  // onto the neighbour, it stays.
  TubeEnd bare = openTubeWithTip({0.07, 0.0, 1.05});
  const Points none;
  const BruteForceSearch empty(none);
  EXPECT_EQ(pcl::l1skeleton::alignTipsWithBranches(bare.graph, bare.radius, none, empty), 0);
  EXPECT_EQ(bare.graph.nodes[3], Eigen::Vector3d(0.07, 0.0, 1.05));
}

} // namespace
