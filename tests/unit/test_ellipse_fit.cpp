/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Circle and ellipse fits of the re-centering (Section 4.4): exact recovery, statistical
 * accuracy against the Cramer-Rao bound, local optimality against brute-force orthogonal
 * distances, degenerate inputs, and the Schur-reduced step against the dense step.
 */
#include <pcl_l1skeleton/recentering/ellipse_fit.h>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace
{
using pcl::l1skeleton::Ellipse2D;
using pcl::l1skeleton::EllipseFitResult;
using Points2 = std::vector<Eigen::Vector2d>;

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

Ellipse2D
makeEllipse(double cx, double cy, double a, double b, double angle)
{
  Ellipse2D e;
  e.center = Eigen::Vector2d(cx, cy);
  e.a = a;
  e.b = b;
  e.angle = angle;
  return e;
}

Eigen::Vector2d
pointAt(const Ellipse2D& e, double t)
{
  const Eigen::Vector2d local(e.a * std::cos(t), e.b * std::sin(t));
  return e.center + Eigen::Rotation2Dd(e.angle).toRotationMatrix() * local;
}

/** count points at parameters t0 + (t1 - t0) i / count (t1 excluded for a full turn). */
Points2
sampleArc(const Ellipse2D& e,
          double t0,
          double t1,
          int count,
          std::vector<double>* phases = nullptr)
{
  const bool full = std::abs(t1 - t0 - 2.0 * kPi) < 1e-12;
  Points2 points;
  for (int i = 0; i < count; ++i) {
    const double t = t0 + (t1 - t0) * i / (full ? count : count - 1);
    points.push_back(pointAt(e, t));
    if (phases)
      phases->push_back(t);
  }
  return points;
}

/** The start that the re-centering uses: algebraic circle refined geometrically. */
Ellipse2D
circleStart(const Points2& points)
{
  Eigen::Vector2d center;
  double radius = 0.0;
  EXPECT_TRUE(pcl::l1skeleton::fitCircleAlgebraic(points, center, radius));
  Eigen::Vector2d refined;
  double refined_radius = 0.0;
  EXPECT_TRUE(
      pcl::l1skeleton::fitCircleGeometric(points, center, radius, refined, refined_radius));
  return makeEllipse(refined.x(), refined.y(), refined_radius, refined_radius, 0.0);
}

/** Difference of two axis angles modulo pi (an ellipse is symmetric under a half turn). */
double
angleDifference(double u, double v)
{
  return std::abs(std::remainder(u - v, kPi));
}

/** Brute-force squared distance of p to the ellipse: dense sampling of the parameter, then
 *  golden-section refinement in the bracket of the best sample. */
double
squaredDistanceToEllipse(const Ellipse2D& e, const Eigen::Vector2d& p)
{
  constexpr int kSamples = 2048;
  const double step = 2.0 * kPi / kSamples;
  int best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSamples; ++i) {
    const double value = (pointAt(e, i * step) - p).squaredNorm();
    if (value < best_value) {
      best_value = value;
      best = i;
    }
  }
  double lo = (best - 1) * step, hi = (best + 1) * step;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 80; ++i) {
    const double m1 = hi - ratio * (hi - lo), m2 = lo + ratio * (hi - lo);
    if ((pointAt(e, m1) - p).squaredNorm() < (pointAt(e, m2) - p).squaredNorm())
      hi = m2;
    else
      lo = m1;
  }
  return std::min(best_value, (pointAt(e, 0.5 * (lo + hi)) - p).squaredNorm());
}

double
geometricCost(const Ellipse2D& e, const Points2& points)
{
  double cost = 0.0;
  for (const Eigen::Vector2d& p : points)
    cost += squaredDistanceToEllipse(e, p);
  return cost;
}

/** Dense Jacobian of the model points c + R(angle) [a cos phi_i, b sin phi_i], 2m by (m + 5),
 *  columns (phi_1..phi_m, c_x, c_y, angle, a, b), written out independently of the library. */
Eigen::MatrixXd
denseJacobian(const Ellipse2D& e, const std::vector<double>& phases)
{
  const int m = static_cast<int>(phases.size());
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(2 * m, m + 5);
  const double c = std::cos(e.angle), s = std::sin(e.angle);
  for (int i = 0; i < m; ++i) {
    const double cp = std::cos(phases[i]), sp = std::sin(phases[i]);
    const double x = e.a * cp, y = e.b * sp; // the point in the ellipse frame
    // model = (cx + c x - s y, cy + s x + c y)
    jacobian(2 * i, i) = -c * e.a * sp - s * e.b * cp;
    jacobian(2 * i + 1, i) = -s * e.a * sp + c * e.b * cp;
    jacobian(2 * i, m) = 1.0;
    jacobian(2 * i + 1, m + 1) = 1.0;
    jacobian(2 * i, m + 2) = -s * x - c * y;
    jacobian(2 * i + 1, m + 2) = c * x - s * y;
    jacobian(2 * i, m + 3) = c * cp;
    jacobian(2 * i + 1, m + 3) = s * cp;
    jacobian(2 * i, m + 4) = -s * sp;
    jacobian(2 * i + 1, m + 4) = c * sp;
  }
  return jacobian;
}

Eigen::VectorXd
residuals(const Points2& points, const Ellipse2D& e, const std::vector<double>& phases)
{
  Eigen::VectorXd r(2 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    r.segment<2>(2 * i) = points[i] - pointAt(e, phases[i]);
  return r;
}

void
expectFiniteResult(const EllipseFitResult& result)
{
  EXPECT_TRUE(result.ellipse.center.allFinite());
  EXPECT_TRUE(std::isfinite(result.ellipse.a));
  EXPECT_TRUE(std::isfinite(result.ellipse.b));
  EXPECT_TRUE(std::isfinite(result.ellipse.angle));
  EXPECT_TRUE(std::isfinite(result.rms));
}

// --- circles ---------------------------------------------------------------------------------

TEST(CircleFit, ExactCirclesFromFullAndPartialArcs)
{
  const double spans[] = {2.0 * kPi, kPi, 2.0 * kPi / 3.0, kPi / 4.0};
  const Ellipse2D circles[] = {makeEllipse(0.0, 0.0, 1.0, 1.0, 0.0),
                               makeEllipse(-3.0, 7.5, 0.02, 0.02, 0.0),
                               makeEllipse(2.0e4, -1.0e4, 40.0, 40.0, 0.0)};
  for (const Ellipse2D& circle : circles) {
    for (const double span : spans) {
      const Points2 points = sampleArc(circle, 0.3, 0.3 + span, 30);
      const double tolerance = 1e-9 * (circle.a + circle.center.norm());
      Eigen::Vector2d center;
      double radius = 0.0;
      // Every algebraic fit is exact on exact data.
      ASSERT_TRUE(pcl::l1skeleton::fitCircleAlgebraic(points, center, radius));
      EXPECT_NEAR((center - circle.center).norm(), 0.0, tolerance) << "span " << span;
      EXPECT_NEAR(radius, circle.a, tolerance);
      // The geometric fit from a displaced start comes back to the exact circle.
      Eigen::Vector2d fitted;
      double fitted_radius = 0.0;
      ASSERT_TRUE(pcl::l1skeleton::fitCircleGeometric(points,
                                                      circle.center +
                                                          Eigen::Vector2d(0.1, -0.05) * circle.a,
                                                      1.2 * circle.a,
                                                      fitted,
                                                      fitted_radius));
      EXPECT_NEAR((fitted - circle.center).norm(), 0.0, tolerance) << "span " << span;
      EXPECT_NEAR(fitted_radius, circle.a, tolerance);
    }
  }
}

TEST(CircleFit, GeometricFitIsALocalMinimumOnNoisyArcs)
{
  Random random(7);
  const Ellipse2D circle = makeEllipse(1.0, 2.0, 3.0, 3.0, 0.0);
  Points2 points = sampleArc(circle, 0.0, 0.8 * kPi, 50);
  for (Eigen::Vector2d& p : points)
    p += 0.05 * Eigen::Vector2d(random.normal(), random.normal());
  Eigen::Vector2d start, center;
  double start_radius = 0.0, radius = 0.0;
  ASSERT_TRUE(pcl::l1skeleton::fitCircleAlgebraic(points, start, start_radius));
  ASSERT_TRUE(pcl::l1skeleton::fitCircleGeometric(points, start, start_radius, center, radius));
  const auto cost = [&points](const Eigen::Vector2d& c, double r) {
    double sum = 0.0;
    for (const Eigen::Vector2d& p : points)
      sum += std::pow((p - c).norm() - r, 2);
    return sum;
  };
  const double best = cost(center, radius);
  const double eps = 1e-3;
  for (int k = 0; k < 3; ++k) {
    for (const double sign : {-1.0, 1.0}) {
      Eigen::Vector3d offset = Eigen::Vector3d::Zero();
      offset(k) = sign * eps;
      EXPECT_GT(cost(center + offset.head<2>(), radius + offset.z()), best);
    }
  }
}

TEST(CircleFit, DegenerateInputsReturnFalse)
{
  const Eigen::Vector2d untouched(42.0, -42.0);
  const std::vector<Points2> inputs = {
      {},
      {{0, 0}, {1, 0}},
      {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {-4, -4}},             // collinear
      {{1, 1}, {1, 1}, {1, 1}, {1, 1}, {1, 1}},               // one point repeated
      {{0, 0}, {1, 0}, {0, 1}, {std::nan(""), 0}, {1, 1}}}; // not finite
  for (const Points2& points : inputs) {
    Eigen::Vector2d center = untouched;
    double radius = -1.0;
    EXPECT_FALSE(pcl::l1skeleton::fitCircleAlgebraic(points, center, radius));
    EXPECT_FALSE(pcl::l1skeleton::fitCircleGeometric(points, {0, 0}, 1.0, center, radius));
    EXPECT_EQ(center, untouched);
    EXPECT_EQ(radius, -1.0);
  }
  const Points2 good = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  Eigen::Vector2d center;
  double radius = 0.0;
  EXPECT_FALSE(pcl::l1skeleton::fitCircleGeometric(good, {0, 0}, 0.0, center, radius));
  EXPECT_FALSE(pcl::l1skeleton::fitCircleGeometric(good, {0, 0}, 1.0, center, radius, 0));
}

// --- ellipses --------------------------------------------------------------------------------

TEST(EllipseFit, ExactEllipsesFromFullAndPartialArcs)
{
  const Ellipse2D ellipses[] = {makeEllipse(0.0, 0.0, 2.0, 1.0, 0.0),
                                makeEllipse(3.0, -2.0, 1.5, 1.0, 0.7),
                                makeEllipse(-1.0, 4.0, 2.5, 1.0, -1.2),
                                makeEllipse(0.5, 0.5, 1.0, 1.0, 0.0), // circle
                                makeEllipse(-7.0, 2.0, 0.3, 0.3, 0.0),
                                makeEllipse(1.0e4, -3.0e4, 20.0, 12.0, 1.5)};
  struct Arc
  {
    double start, span;
  };
  // Partial arcs centred on the end of the major axis and on the end of the minor axis.
  const Arc arcs[] = {{0.0, 2.0 * kPi},
                      {-0.5 * kPi, kPi},
                      {0.0, kPi},
                      {-kPi / 3.0, 2.0 * kPi / 3.0},
                      {kPi / 6.0, 2.0 * kPi / 3.0}};
  for (const Ellipse2D& truth : ellipses) {
    for (const Arc& arc : arcs) {
      const Points2 points = sampleArc(truth, arc.start, arc.start + arc.span, 40);
      EllipseFitResult result;
      const bool ok = pcl::l1skeleton::fitEllipseGeometric(points, circleStart(points), result);
      SCOPED_TRACE(::testing::Message() << "ellipse a=" << truth.a << " b=" << truth.b
                                        << " arc " << arc.start << " + " << arc.span);
      ASSERT_TRUE(ok);
      EXPECT_TRUE(result.converged);
      const double tolerance = 1e-6 * truth.b;
      EXPECT_NEAR((result.ellipse.center - truth.center).norm(), 0.0, tolerance);
      EXPECT_NEAR(result.ellipse.a, truth.a, tolerance);
      EXPECT_NEAR(result.ellipse.b, truth.b, tolerance);
      EXPECT_GE(result.ellipse.a, result.ellipse.b);
      if (truth.a != truth.b) {
        EXPECT_LT(angleDifference(result.ellipse.angle, truth.angle), 1e-6);
      }
      EXPECT_LT(result.rms, tolerance);
    }
  }
}

TEST(EllipseFit, NoisyEllipsesWithinTheCramerRaoTolerance)
{
  // With isotropic Gaussian noise the geometric fit is the maximum-likelihood estimate, so
  // its covariance is close to sigma^2 (J^T J)^-1 (parameter block, J at the true ellipse
  // and phases). We allow 5 standard deviations plus the O(sigma^2 / b) bias of the
  // errors-in-variables estimate, bounded generously by 4 sigma^2 / b.
  Random random(2024);
  const Ellipse2D ellipses[] = {makeEllipse(0.0, 0.0, 2.0, 1.0, 0.3),
                                makeEllipse(5.0, 1.0, 1.0, 1.0, 0.0),
                                makeEllipse(-2.0, 3.0, 3.0, 2.0, -0.9)};
  const double spans[] = {2.0 * kPi, kPi};
  for (const Ellipse2D& truth : ellipses) {
    for (const double span : spans) {
      for (const double noise : {0.01, 0.02}) {
        const double sigma = noise * truth.b;
        std::vector<double> phases;
        Points2 points = sampleArc(truth, 0.2, 0.2 + span, 200, &phases);
        for (Eigen::Vector2d& p : points)
          p += sigma * Eigen::Vector2d(random.normal(), random.normal());

        Eigen::MatrixXd jacobian = denseJacobian(truth, phases);
        const int m = static_cast<int>(phases.size());
        // A circle's angle is not identifiable (J^T J is singular): fix it.
        if (truth.a == truth.b)
          jacobian.col(m + 2).setZero();
        Eigen::MatrixXd information = jacobian.transpose() * jacobian;
        if (truth.a == truth.b)
          information(m + 2, m + 2) = 1.0;
        const Eigen::MatrixXd covariance = sigma * sigma * information.inverse();
        const double bias = 4.0 * sigma * sigma / truth.b;
        const auto tolerance = [&](int k) {
          return 5.0 * std::sqrt(covariance(m + k, m + k)) + bias;
        };

        EllipseFitResult result;
        SCOPED_TRACE(::testing::Message()
                     << "ellipse a=" << truth.a << " b=" << truth.b << " span " << span
                     << " noise " << noise);
        ASSERT_TRUE(pcl::l1skeleton::fitEllipseGeometric(points, circleStart(points), result));
        EXPECT_NEAR(result.ellipse.center.x(), truth.center.x(), tolerance(0));
        EXPECT_NEAR(result.ellipse.center.y(), truth.center.y(), tolerance(1));
        EXPECT_NEAR(result.ellipse.a, truth.a, tolerance(3));
        EXPECT_NEAR(result.ellipse.b, truth.b, tolerance(4));
        if (truth.a != truth.b) {
          EXPECT_LT(angleDifference(result.ellipse.angle, truth.angle), tolerance(2));
        }
        // Only the noise normal to the ellipse remains (the phases absorb the tangential
        // part), so the RMS distance estimates sigma sqrt(1 - 5/m) (5 more unknowns), with
        // a relative standard deviation of 1/sqrt(2m); allow 4 of those.
        EXPECT_NEAR(
            result.rms, sigma * std::sqrt(1.0 - 5.0 / m), 4.0 * sigma / std::sqrt(2.0 * m));
      }
    }
  }
}

TEST(EllipseFit, ResultIsALocalMinimumOfTheOrthogonalDistances)
{
  Random random(99);
  const Ellipse2D ellipses[] = {makeEllipse(0.0, 0.0, 2.0, 1.0, 0.4),
                                makeEllipse(1.0, -1.0, 1.3, 0.8, 2.0)};
  for (const Ellipse2D& truth : ellipses) {
    for (const double span : {2.0 * kPi, 0.9 * kPi}) {
      Points2 points = sampleArc(truth, 0.1, 0.1 + span, 60);
      for (Eigen::Vector2d& p : points)
        p += 0.03 * truth.b * Eigen::Vector2d(random.normal(), random.normal());
      EllipseFitResult result;
      ASSERT_TRUE(pcl::l1skeleton::fitEllipseGeometric(points, circleStart(points), result));
      const double best = geometricCost(result.ellipse, points);
      // The reported RMS is the RMS orthogonal distance.
      EXPECT_NEAR(result.rms * result.rms * points.size(), best, 1e-8 * best);
      // Perturbing any parameter, or a mix of them, increases the orthogonal distances.
      Random directions(5);
      for (int trial = 0; trial < 16; ++trial) {
        Eigen::Matrix<double, 5, 1> direction = Eigen::Matrix<double, 5, 1>::Zero();
        if (trial < 10)
          direction(trial / 2) = trial % 2 == 0 ? 1.0 : -1.0;
        else
          for (int k = 0; k < 5; ++k)
            direction(k) = directions.normal();
        direction *= 1e-3 / direction.norm();
        Ellipse2D perturbed = result.ellipse;
        perturbed.center += truth.b * direction.head<2>();
        perturbed.angle += direction(2);
        perturbed.a += truth.b * direction(3);
        perturbed.b += truth.b * direction(4);
        EXPECT_GT(geometricCost(perturbed, points), best) << "direction " << trial;
      }
    }
  }
}

TEST(EllipseFit, DegenerateInputsReturnFalseWithoutNaN)
{
  const Ellipse2D start = makeEllipse(0.0, 0.0, 1.0, 1.0, 0.0);
  Points2 four = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  Points2 repeated; // 12 points but only 4 distinct ones: the ellipse is not determined
  for (int i = 0; i < 3; ++i)
    repeated.insert(repeated.end(), four.begin(), four.end());
  Points2 collinear;
  for (int i = 0; i < 20; ++i)
    collinear.emplace_back(0.5 * i, 1.0 - 0.25 * i);
  const Points2 identical(10, Eigen::Vector2d(3.0, 4.0));
  Points2 not_finite = sampleArc(start, 0.0, 2.0 * kPi, 10);
  not_finite[3].x() = std::numeric_limits<double>::infinity();
  for (const Points2& points : {Points2(), four, repeated, collinear, identical, not_finite}) {
    EllipseFitResult result;
    EXPECT_FALSE(pcl::l1skeleton::fitEllipseGeometric(points, start, result));
    EXPECT_FALSE(result.converged);
    expectFiniteResult(result);
  }
  // Invalid starts and iteration caps.
  const Points2 good = sampleArc(makeEllipse(0, 0, 2, 1, 0), 0.0, 2.0 * kPi, 20);
  for (const Ellipse2D& bad : {makeEllipse(0, 0, 1, 0, 0),
                               makeEllipse(0, 0, -1, 1, 0),
                               makeEllipse(std::nan(""), 0, 1, 1, 0),
                               makeEllipse(0, 0, 1, 1, std::numeric_limits<double>::infinity())}) {
    EllipseFitResult result;
    EXPECT_FALSE(pcl::l1skeleton::fitEllipseGeometric(good, bad, result));
    expectFiniteResult(result);
  }
  EllipseFitResult result;
  EXPECT_FALSE(pcl::l1skeleton::fitEllipseGeometric(good, start, result, 0));
  expectFiniteResult(result);
}

TEST(EllipseFit, NearlyStraightArcsFailOrStayFinite)
{
  // A tiny arc of a huge circle looks like a line: the fit must not produce NaN, and if it
  // claims success the ellipse must still pass through the points.
  const Ellipse2D huge = makeEllipse(0.0, 1.0e6, 1.0e6, 1.0e6, 0.0);
  const Points2 points = sampleArc(huge, -0.5 * kPi - 1e-6, -0.5 * kPi + 1e-6, 20);
  EllipseFitResult result;
  const bool ok =
      pcl::l1skeleton::fitEllipseGeometric(points, makeEllipse(0.0, 2.0, 1.0, 1.0, 0.0), result);
  expectFiniteResult(result);
  if (ok) {
    EXPECT_LT(result.rms, 1e-3);
  }
}

TEST(EllipseFit, IterationCapIsReported)
{
  const Ellipse2D truth = makeEllipse(0.0, 0.0, 3.0, 1.0, 0.5);
  const Points2 points = sampleArc(truth, 0.0, 2.0 * kPi, 30);
  EllipseFitResult result;
  EXPECT_FALSE(pcl::l1skeleton::fitEllipseGeometric(points, circleStart(points), result, 1));
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.iterations, 1);
  expectFiniteResult(result);
}

TEST(EllipseFit, SchurStepEqualsTheDenseStep)
{
  Random random(3);
  const Ellipse2D truth = makeEllipse(0.3, -0.2, 1.7, 0.9, 0.6);
  Points2 points = sampleArc(truth, 0.0, 2.0 * kPi, 7);
  for (Eigen::Vector2d& p : points)
    p += 0.1 * Eigen::Vector2d(random.normal(), random.normal());
  // A current iterate away from the data, with phases away from the projections.
  const Ellipse2D current = makeEllipse(0.4, -0.1, 1.5, 1.0, 0.5);
  std::vector<double> phases;
  for (std::size_t i = 0; i < points.size(); ++i)
    phases.push_back(2.0 * kPi * i / points.size() + 0.2 * random.normal());

  // The test's own Jacobian against central differences of the model.
  const Eigen::MatrixXd jacobian = denseJacobian(current, phases);
  const int m = static_cast<int>(points.size());
  const double h = 1e-6;
  for (int k = 0; k < m + 5; ++k) {
    Ellipse2D plus = current, minus = current;
    std::vector<double> phases_plus = phases, phases_minus = phases;
    if (k < m) {
      phases_plus[k] += h;
      phases_minus[k] -= h;
    }
    else {
      double* fields_plus[] = {&plus.center.x(), &plus.center.y(), &plus.angle, &plus.a, &plus.b};
      double* fields_minus[] = {
          &minus.center.x(), &minus.center.y(), &minus.angle, &minus.a, &minus.b};
      *fields_plus[k - m] += h;
      *fields_minus[k - m] -= h;
    }
    // residual = p - model, so the model's derivative is minus the residual's.
    const Eigen::VectorXd numeric =
        -(residuals(points, plus, phases_plus) - residuals(points, minus, phases_minus)) / (2 * h);
    EXPECT_LT((numeric - jacobian.col(k)).norm(), 1e-8) << "column " << k;
  }

  const Eigen::VectorXd r = residuals(points, current, phases);
  for (const double damping : {0.0, 1e-3, 0.5, 10.0}) {
    // Dense reference: the (m + 5) x (m + 5) damped normal equations...
    Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    normal.diagonal() *= 1.0 + damping;
    const Eigen::VectorXd dense = normal.ldlt().solve(jacobian.transpose() * r);
    // ...and, undamped, the least-squares solution of J delta = r by QR.
    if (damping == 0.0) {
      const Eigen::VectorXd qr = jacobian.colPivHouseholderQr().solve(r);
      EXPECT_LT((qr - dense).norm(), 1e-10 * dense.norm());
    }
    Eigen::Matrix<double, 5, 1> delta;
    std::vector<double> delta_phases;
    ASSERT_TRUE(pcl::l1skeleton::computeEllipseFitStep(
        points, current, phases, damping, delta, delta_phases));
    ASSERT_EQ(delta_phases.size(), points.size());
    Eigen::VectorXd schur(m + 5);
    for (int i = 0; i < m; ++i)
      schur(i) = delta_phases[i];
    schur.tail<5>() = delta;
    EXPECT_LT((schur - dense).norm(), 1e-10 * dense.norm()) << "damping " << damping;
  }

  // A circle's angle is free (the phases absorb a rotation): with damping the step exists
  // and does not move the model along that free direction.
  const Points2 circle_points = sampleArc(makeEllipse(0, 0, 1, 1, 0), 0.0, 2.0 * kPi, 7);
  const std::vector<double> circle_phases = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  Eigen::Matrix<double, 5, 1> delta;
  std::vector<double> delta_phases;
  EXPECT_TRUE(pcl::l1skeleton::computeEllipseFitStep(
      circle_points, makeEllipse(0, 0, 1, 1, 0), circle_phases, 1e-3, delta, delta_phases));
  EXPECT_TRUE(delta.allFinite());
  EXPECT_FALSE(pcl::l1skeleton::computeEllipseFitStep(
      circle_points, makeEllipse(0, 0, 1, 1, 0), {0.0}, 1e-3, delta, delta_phases));
}

} // namespace
