/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/recentering/ellipse_fit.h>

#include <pcl/console/print.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// All fits run on points centred at their centroid and scaled to unit RMS distance from
// it, so these thresholds are relative to the extent of the points.

// A step that moves the fitted model points by less than this (RMS) ends the iteration.
constexpr double kStepTolerance = 1e-10;
/** Marquardt's lambda, updated by Nielsen's rule (Madsen, Nielsen, Tingleff, "Methods for
 *  non-linear least squares problems", 2004): after a success it shrinks smoothly with the
 *  gain ratio, after a failure it grows geometrically faster. Plain "divide by 10 / multiply
 *  by 10" oscillates between a rejected and an accepted value in curved valleys, wasting
 *  every second step. */
struct Damping
{
  double lambda = 1e-3;
  double growth = 2.0;

  /** The step was taken: cost fell to new_cost, the linear model predicted predicted_cost. */
  void
  accept(double cost, double new_cost, double predicted_cost)
  {
    const double predicted = cost - predicted_cost;
    const double ratio = predicted > 0.0 ? (cost - new_cost) / predicted : 1.0;
    lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * ratio - 1.0, 3));
    lambda = std::max(lambda, 1e-12);
    growth = 2.0;
  }

  void
  reject()
  {
    lambda *= growth;
    growth *= 2.0;
  }

  /** Beyond this the step is pure, vanishing gradient descent: the iteration is stuck. */
  bool
  usable() const
  {
    return lambda < 1e12;
  }
};

// A centre or axis beyond this is a runaway fit (the points look straight from there).
constexpr double kRunaway = 1e3;
// A minor semi-axis below this is a collapsed fit (the points look collinear).
constexpr double kMinAxis = 1e-6;
// The points are collinear when their covariance's eigenvalue ratio is below this.
constexpr double kCollinear = 1e-12;

constexpr double kPi = 3.14159265358979323846;

/** \brief Centroid and scale of a point set, and the points mapped to (p - centroid) / scale. */
struct NormalizedPoints
{
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double scale = 1.0;
  std::vector<Eigen::Vector2d> points;
};

/** Check that points are finite, have at least min_distinct distinct members and do not lie
 *  on a line; then normalise them. */
bool
normalizePoints(const std::vector<Eigen::Vector2d>& points,
                std::size_t min_distinct,
                const char* caller,
                NormalizedPoints& out)
{
  if (points.size() < min_distinct) {
    PCL_DEBUG("[pcl::l1skeleton::%s] %zu points, at least %zu needed.\n",
              caller,
              points.size(),
              min_distinct);
    return false;
  }
  for (const Eigen::Vector2d& p : points) {
    if (!p.allFinite()) {
      PCL_DEBUG("[pcl::l1skeleton::%s] non-finite point.\n", caller);
      return false;
    }
  }
  // Duplicates carry no information: n copies of 4 points still leave a free ellipse.
  std::vector<Eigen::Vector2d> sorted = points;
  const auto less = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.x() < v.x() || (u.x() == v.x() && u.y() < v.y());
  };
  std::sort(sorted.begin(), sorted.end(), less);
  const std::size_t distinct =
      static_cast<std::size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
  if (distinct < min_distinct) {
    PCL_DEBUG("[pcl::l1skeleton::%s] %zu distinct points, at least %zu needed.\n",
              caller,
              distinct,
              min_distinct);
    return false;
  }

  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points)
    centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points)
    covariance += (p - centroid) * (p - centroid).transpose();
  covariance /= static_cast<double>(points.size());
  // Closed-form eigenvalues of the symmetric 2x2 covariance.
  const double half_trace = 0.5 * covariance.trace();
  const double root = std::hypot(0.5 * (covariance(0, 0) - covariance(1, 1)), covariance(0, 1));
  const double largest = half_trace + root;
  const double smallest = std::max(0.0, half_trace - root);
  if (!(largest > 0.0) || smallest <= kCollinear * largest) {
    PCL_DEBUG("[pcl::l1skeleton::%s] the points are collinear.\n", caller);
    return false;
  }

  out.centroid = centroid;
  out.scale = std::sqrt(covariance.trace()); // RMS distance to the centroid
  out.points.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    out.points[i] = (points[i] - centroid) / out.scale;
  return true;
}

/** Sum of squared geometric circle residuals (|p - c| - r)^2. */
double
circleCost(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& center, double radius)
{
  double cost = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const double r = (p - center).norm() - radius;
    cost += r * r;
  }
  return cost;
}

/** cos and sin of every phase: the fit reads them in its cost, its step and its step size,
 *  and the sines and cosines of the phases were most of its time on real scans (a third of
 *  a plant scan's run), so each is computed once per phase value and handed along. */
struct PhaseTrig
{
  std::vector<double> cos, sin;

  void
  assign(const std::vector<double>& phases)
  {
    cos.resize(phases.size());
    sin.resize(phases.size());
    for (std::size_t i = 0; i < phases.size(); ++i) {
      cos[i] = std::cos(phases[i]);
      sin[i] = std::sin(phases[i]);
    }
  }
};

/** Sum of squared parametric ellipse residuals |p_i - e(phi_i)|^2, e(phi) = c + R(angle)
 *  [a cos phi, b sin phi], from the phases' cos and sin. */
double
ellipseCost(const std::vector<Eigen::Vector2d>& points, const Ellipse2D& e, const PhaseTrig& trig)
{
  const double ca = std::cos(e.angle), sa = std::sin(e.angle);
  double cost = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = e.a * trig.cos[i], y = e.b * trig.sin[i];
    const Eigen::Vector2d model = e.center + Eigen::Vector2d(ca * x - sa * y, sa * x + ca * y);
    cost += (points[i] - model).squaredNorm();
  }
  return cost;
}

/** Move each phase to the foot point of its point on the ellipse: a few safeguarded Newton
 *  steps on |p - e(phi)|^2 from the given phase. The linearised step already moves the
 *  phases to first order; finishing the projection removes the curvature error that would
 *  otherwise force tiny steps along the curved valley of the joint problem (the iteration
 *  then follows the geometric distance of the ellipse alone, as in variable projection).
 *  trig receives the cos and sin of the final phases: those of the accepted trial, kept
 *  rather than computed again. */
void
projectPhases(const std::vector<Eigen::Vector2d>& points,
              const Ellipse2D& e,
              std::vector<double>& phases,
              PhaseTrig& trig)
{
  const double ca = std::cos(e.angle), sa = std::sin(e.angle);
  trig.cos.resize(points.size());
  trig.sin.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Work in the ellipse frame, where e(phi) = (a cos phi, b sin phi).
    const Eigen::Vector2d d = points[i] - e.center;
    const double x = ca * d.x() + sa * d.y(), y = -sa * d.x() + ca * d.y();
    const auto distance = [&](double c, double s) {
      return std::pow(x - e.a * c, 2) + std::pow(y - e.b * s, 2);
    };
    double phi = phases[i];
    double c = std::cos(phi), s = std::sin(phi);
    double value = distance(c, s);
    for (int iteration = 0; iteration < 8; ++iteration) {
      const double rx = x - e.a * c, ry = y - e.b * s;
      // Half the first and second derivatives of the squared distance.
      const double gradient = rx * e.a * s - ry * e.b * c;
      const double curvature =
          e.a * e.a * s * s + e.b * e.b * c * c + rx * e.a * c + ry * e.b * s;
      if (!(curvature > 0.0))
        break; // not locally convex here: keep the linearised phase
      double step = -gradient / curvature;
      double next_c = std::cos(phi + step), next_s = std::sin(phi + step);
      double next_value = distance(next_c, next_s);
      for (int halving = 0; halving < 4 && next_value > value; ++halving) {
        step *= 0.5;
        next_c = std::cos(phi + step);
        next_s = std::sin(phi + step);
        next_value = distance(next_c, next_s);
      }
      if (!(next_value <= value))
        break;
      phi += step;
      c = next_c;
      s = next_s;
      value = next_value;
      if (std::abs(step) <= 1e-15 * (1.0 + std::abs(phi)))
        break;
    }
    phases[i] = phi;
    trig.cos[i] = c;
    trig.sin[i] = s;
  }
}

bool
validEllipse(const Ellipse2D& e)
{
  return e.center.allFinite() && std::isfinite(e.angle) && std::isfinite(e.a) &&
         std::isfinite(e.b) && e.a > 0.0 && e.b > 0.0;
}

/** Bring an ellipse to the documented form: a >= b, angle in (-pi/2, pi/2]. */
Ellipse2D
canonicalEllipse(Ellipse2D e)
{
  if (e.b > e.a) {
    std::swap(e.a, e.b);
    e.angle += 0.5 * kPi;
  }
  // The ellipse is symmetric under a half turn, so the angle is defined modulo pi.
  e.angle = std::remainder(e.angle, kPi);
  if (e.angle <= -0.5 * kPi)
    e.angle += kPi;
  return e;
}

} // namespace

bool
fitCircleAlgebraic(const std::vector<Eigen::Vector2d>& points,
                   Eigen::Vector2d& center,
                   double& radius)
{
  NormalizedPoints normalized;
  if (!normalizePoints(points, 3, "fitCircleAlgebraic", normalized))
    return false;

  // Moments of the centred points (Chernov, "Circular and linear regression", 2010).
  double mxx = 0, myy = 0, mxy = 0, mxz = 0, myz = 0, mzz = 0;
  for (const Eigen::Vector2d& p : normalized.points) {
    const double x = p.x(), y = p.y(), z = x * x + y * y;
    mxx += x * x;
    myy += y * y;
    mxy += x * y;
    mxz += x * z;
    myz += y * z;
    mzz += z * z;
  }
  const double n = static_cast<double>(normalized.points.size());
  mxx /= n;
  myy /= n;
  mxy /= n;
  mxz /= n;
  myz /= n;
  mzz /= n;

  // Taubin's fit is the smallest root of a cubic; Newton from 0 reaches it monotonically.
  const double mz = mxx + myy;
  const double cov_xy = mxx * myy - mxy * mxy;
  const double var_z = mzz - mz * mz;
  const double a3 = 4.0 * mz;
  const double a2 = -3.0 * mz * mz - mzz;
  const double a1 = var_z * mz + 4.0 * cov_xy * mz - mxz * mxz - myz * myz;
  const double a0 = mxz * (mxz * myy - myz * mxy) + myz * (myz * mxx - mxz * mxy) - var_z * cov_xy;
  double eta = 0.0;
  double value = a0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double derivative = a1 + eta * (2.0 * a2 + 3.0 * eta * a3);
    const double next = eta - value / derivative;
    if (!std::isfinite(next) || next == eta)
      break;
    const double next_value = a0 + next * (a1 + next * (a2 + next * a3));
    // Newton on this cubic decreases |value| until the root; growth means roundoff.
    if (std::abs(next_value) >= std::abs(value))
      break;
    eta = next;
    value = next_value;
  }
  if (eta < 0.0) // a negative root is roundoff around 0 (exact data): use the Kasa limit
    eta = 0.0;

  const double det = 2.0 * (eta * eta - eta * mz + cov_xy);
  const Eigen::Vector2d c((mxz * (myy - eta) - myz * mxy) / det,
                          (myz * (mxx - eta) - mxz * mxy) / det);
  const double r = std::sqrt(c.squaredNorm() + mz);
  if (!c.allFinite() || !std::isfinite(r) || c.norm() > kRunaway || r > kRunaway) {
    PCL_DEBUG("[pcl::l1skeleton::fitCircleAlgebraic] the points are nearly collinear.\n");
    return false;
  }
  center = normalized.centroid + normalized.scale * c;
  radius = normalized.scale * r;
  return true;
}

bool
fitCircleGeometric(const std::vector<Eigen::Vector2d>& points,
                   const Eigen::Vector2d& initial_center,
                   double initial_radius,
                   Eigen::Vector2d& center,
                   double& radius,
                   int max_iterations)
{
  if (max_iterations < 1) {
    PCL_ERROR("[pcl::l1skeleton::fitCircleGeometric] max_iterations is %d, must be >= 1.\n",
              max_iterations);
    return false;
  }
  if (!initial_center.allFinite() || !std::isfinite(initial_radius) || !(initial_radius > 0.0)) {
    PCL_ERROR("[pcl::l1skeleton::fitCircleGeometric] the initial circle is not finite with "
              "initial_radius > 0.\n");
    return false;
  }
  NormalizedPoints normalized;
  if (!normalizePoints(points, 3, "fitCircleGeometric", normalized))
    return false;
  const std::vector<Eigen::Vector2d>& q = normalized.points;
  const double n = static_cast<double>(q.size());

  Eigen::Vector2d c = (initial_center - normalized.centroid) / normalized.scale;
  double r = initial_radius / normalized.scale;
  double cost = circleCost(q, c, r);
  Damping damping;
  std::vector<Eigen::Vector3d> rows(q.size());
  std::vector<double> f(q.size());
  for (int iteration = 0; iteration < max_iterations && damping.usable(); ++iteration) {
    // Residual f_i = |q_i - c| - r, gradient (-(q_i - c)/|q_i - c|, -1).
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtf = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Eigen::Vector2d d = q[i] - c;
      const double distance = d.norm();
      // A point at the centre has no radial direction; it only pulls on the radius.
      const Eigen::Vector2d direction =
          distance > 0.0 ? Eigen::Vector2d(d / distance) : Eigen::Vector2d::Zero();
      rows[i] = Eigen::Vector3d(-direction.x(), -direction.y(), -1.0);
      f[i] = distance - r;
      jtj += rows[i] * rows[i].transpose();
      jtf += rows[i] * f[i];
    }
    Eigen::Matrix3d system = jtj;
    system.diagonal() *= 1.0 + damping.lambda;
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(system);
    const Eigen::Vector3d step = ldlt.solve(-jtf);
    if (ldlt.info() != Eigen::Success || !step.allFinite()) {
      damping.reject();
      continue;
    }
    // Step size for convergence: RMS change of the residuals predicted by the linear model.
    double movement = 0.0, predicted_cost = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double change = rows[i].dot(step);
      movement += change * change;
      predicted_cost += (f[i] + change) * (f[i] + change);
    }
    movement = std::sqrt(movement / n);

    const Eigen::Vector2d trial_c = c + step.head<2>();
    const double trial_r = r + step.z();
    const double trial_cost = trial_r > 0.0 ? circleCost(q, trial_c, trial_r) : cost;
    if (trial_cost < cost) {
      damping.accept(cost, trial_cost, predicted_cost);
      c = trial_c;
      r = trial_r;
      cost = trial_cost;
      if (c.norm() > kRunaway || r > kRunaway) {
        PCL_DEBUG("[pcl::l1skeleton::fitCircleGeometric] the circle runs away.\n");
        return false;
      }
    }
    else {
      damping.reject();
    }
    if (movement <= kStepTolerance) {
      center = normalized.centroid + normalized.scale * c;
      radius = normalized.scale * r;
      return true;
    }
  }
  PCL_DEBUG("[pcl::l1skeleton::fitCircleGeometric] no convergence.\n");
  return false;
}

namespace
{
/** computeEllipseFitStep() from the cos and sin of the phases. */
bool
ellipseFitStep(const std::vector<Eigen::Vector2d>& points,
               const Ellipse2D& ellipse,
               const PhaseTrig& trig,
               double damping,
               Eigen::Matrix<double, 5, 1>& delta,
               std::vector<double>& delta_phases)
{
  using Vector5d = Eigen::Matrix<double, 5, 1>;
  using Matrix5d = Eigen::Matrix<double, 5, 5>;
  const double ca = std::cos(ellipse.angle), sa = std::sin(ellipse.angle);
  const Eigen::Matrix2d rotation = (Eigen::Matrix2d() << ca, -sa, sa, ca).finished();
  const double scale_phases = 1.0 + damping;

  // J^T J = [U W; W^T V] with U diagonal (one entry per phase); J^T r = [g; h].
  // The reduced system is (V' - W^T U'^-1 W) delta = h - W^T U'^-1 g.
  Matrix5d v = Matrix5d::Zero();
  Vector5d h = Vector5d::Zero();
  Matrix5d reduction = Matrix5d::Zero();
  Vector5d rhs_reduction = Vector5d::Zero();
  std::vector<double> u(points.size()), g(points.size());
  std::vector<Vector5d> w(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double cp = trig.cos[i], sp = trig.sin[i];
    const Eigen::Vector2d residual =
        points[i] - ellipse.center - rotation * Eigen::Vector2d(ellipse.a * cp, ellipse.b * sp);
    // Derivatives of the model point c + R [a cos phi, b sin phi].
    const Eigen::Vector2d d_phase = rotation * Eigen::Vector2d(-ellipse.a * sp, ellipse.b * cp);
    Eigen::Matrix<double, 2, 5> b;
    b.col(0) = Eigen::Vector2d(1.0, 0.0);
    b.col(1) = Eigen::Vector2d(0.0, 1.0);
    b.col(2) = rotation * Eigen::Vector2d(-ellipse.b * sp, ellipse.a * cp);
    b.col(3) = rotation.col(0) * cp;
    b.col(4) = rotation.col(1) * sp;

    u[i] = d_phase.squaredNorm();
    g[i] = d_phase.dot(residual);
    w[i] = b.transpose() * d_phase;
    v += b.transpose() * b;
    h += b.transpose() * residual;
    const double u_damped = u[i] * scale_phases;
    if (!(u_damped > 0.0))
      return false;
    reduction += w[i] * w[i].transpose() / u_damped;
    rhs_reduction += w[i] * (g[i] / u_damped);
  }
  Matrix5d system = v;
  system.diagonal() *= 1.0 + damping;
  system -= reduction;
  const Eigen::LLT<Matrix5d> llt(system);
  if (llt.info() != Eigen::Success)
    return false;
  delta = llt.solve(h - rhs_reduction);
  if (!delta.allFinite())
    return false;
  delta_phases.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    delta_phases[i] = (g[i] - w[i].dot(delta)) / (u[i] * scale_phases);
  return true;
}
} // namespace

bool
computeEllipseFitStep(const std::vector<Eigen::Vector2d>& points,
                      const Ellipse2D& ellipse,
                      const std::vector<double>& phases,
                      double damping,
                      Eigen::Matrix<double, 5, 1>& delta,
                      std::vector<double>& delta_phases)
{
  if (points.size() != phases.size() || !(damping >= 0.0))
    return false;
  PhaseTrig trig;
  trig.assign(phases);
  return ellipseFitStep(points, ellipse, trig, damping, delta, delta_phases);
}

bool
fitEllipseGeometric(const std::vector<Eigen::Vector2d>& points,
                    const Ellipse2D& initial,
                    EllipseFitResult& result,
                    int max_iterations)
{
  result = EllipseFitResult();
  if (!validEllipse(initial)) {
    PCL_ERROR("[pcl::l1skeleton::fitEllipseGeometric] the initial ellipse is not finite with "
              "a > 0 and b > 0.\n");
    return false;
  }
  result.ellipse = canonicalEllipse(initial);
  if (max_iterations < 1) {
    PCL_ERROR("[pcl::l1skeleton::fitEllipseGeometric] max_iterations is %d, must be >= 1.\n",
              max_iterations);
    return false;
  }
  NormalizedPoints normalized;
  if (!normalizePoints(points, 5, "fitEllipseGeometric", normalized))
    return false;
  const std::vector<Eigen::Vector2d>& q = normalized.points;
  const double n = static_cast<double>(q.size());
  const auto to_input = [&normalized](Ellipse2D e) {
    e.center = normalized.centroid + normalized.scale * e.center;
    e.a *= normalized.scale;
    e.b *= normalized.scale;
    return canonicalEllipse(e);
  };

  Ellipse2D e = initial;
  e.center = (initial.center - normalized.centroid) / normalized.scale;
  e.a /= normalized.scale;
  e.b /= normalized.scale;
  // Initial phases: the angle of each point in the frame where the ellipse is a unit circle.
  std::vector<double> phases(q.size());
  {
    const double ca = std::cos(e.angle), sa = std::sin(e.angle);
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Eigen::Vector2d d = q[i] - e.center;
      phases[i] = std::atan2((-sa * d.x() + ca * d.y()) / e.b, (ca * d.x() + sa * d.y()) / e.a);
    }
  }
  PhaseTrig trig, trial_trig; // cos and sin of phases and trial_phases
  projectPhases(q, e, phases, trig);
  double cost = ellipseCost(q, e, trig);
  result.rms = normalized.scale * std::sqrt(cost / n);

  Damping damping;
  Eigen::Matrix<double, 5, 1> delta;
  std::vector<double> delta_phases;
  std::vector<double> trial_phases(q.size());
  while (result.iterations < max_iterations && damping.usable()) {
    ++result.iterations;
    if (!ellipseFitStep(q, e, trig, damping.lambda, delta, delta_phases)) {
      damping.reject(); // not positive definite: only more damping can help
      continue;
    }
    // The change of the model points predicted by the linearisation, J [delta_phi; delta].
    // Its RMS is the step size used for convergence: unlike the parameter step it does not
    // see the free angle of a circle.
    double movement = 0.0;
    double predicted_cost = 0.0;
    {
      const double ca = std::cos(e.angle), sa = std::sin(e.angle);
      const Eigen::Matrix2d rotation = (Eigen::Matrix2d() << ca, -sa, sa, ca).finished();
      for (std::size_t i = 0; i < q.size(); ++i) {
        const double cp = trig.cos[i], sp = trig.sin[i];
        const Eigen::Vector2d residual =
            q[i] - e.center - rotation * Eigen::Vector2d(e.a * cp, e.b * sp);
        const Eigen::Vector2d change =
            delta.head<2>() +
            rotation * Eigen::Vector2d(-e.a * sp * delta_phases[i] - e.b * sp * delta(2) +
                                           cp * delta(3),
                                       e.b * cp * delta_phases[i] + e.a * cp * delta(2) +
                                           sp * delta(4));
        movement += change.squaredNorm();
        predicted_cost += (residual - change).squaredNorm();
      }
      movement = std::sqrt(movement / n);
    }

    Ellipse2D trial = e;
    trial.center += delta.head<2>();
    trial.angle += delta(2);
    trial.a += delta(3);
    trial.b += delta(4);
    bool improved = false;
    double trial_cost = cost;
    if (validEllipse(trial)) {
      for (std::size_t i = 0; i < q.size(); ++i)
        trial_phases[i] = phases[i] + delta_phases[i];
      projectPhases(q, trial, trial_phases, trial_trig);
      trial_cost = ellipseCost(q, trial, trial_trig);
      improved = trial_cost < cost;
    }
    if (improved) {
      damping.accept(cost, trial_cost, predicted_cost);
      e = trial;
      phases.swap(trial_phases);
      std::swap(trig, trial_trig);
      cost = trial_cost;
      result.ellipse = to_input(e);
      result.rms = normalized.scale * std::sqrt(cost / n);
      if (std::min(e.a, e.b) < kMinAxis) {
        PCL_DEBUG("[pcl::l1skeleton::fitEllipseGeometric] the minor axis collapses.\n");
        return false;
      }
      if (std::max(e.a, e.b) > kRunaway || e.center.norm() > kRunaway) {
        PCL_DEBUG("[pcl::l1skeleton::fitEllipseGeometric] the ellipse runs away.\n");
        return false;
      }
    }
    else {
      damping.reject();
    }
    if (movement <= kStepTolerance) {
      result.converged = true;
      return true;
    }
  }
  PCL_DEBUG("[pcl::l1skeleton::fitEllipseGeometric] no convergence after %d steps.\n",
            result.iterations);
  return false;
}

} // namespace l1skeleton
} // namespace pcl
