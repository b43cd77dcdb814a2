/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <Eigen/Core>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief An ellipse in the plane: the points c + R(angle) [a cos t, b sin t], t in [0, 2 pi).
 *
 * The fits return a >= b > 0 and angle in (-pi/2, pi/2]; as input (initial guesses) any
 * a > 0, b > 0 and any finite angle is accepted. */
struct Ellipse2D
{
  Eigen::Vector2d center = Eigen::Vector2d::Zero(); //!< centre c
  double a = 1.0;                                   //!< semi-axis along the rotated x axis
  double b = 1.0;                                   //!< semi-axis along the rotated y axis
  double angle = 0.0; //!< rotation R(angle) of the a-axis from the x axis, radians
};

/** \brief Outcome of fitEllipseGeometric(). */
struct EllipseFitResult
{
  Ellipse2D ellipse; //!< the fitted ellipse (a >= b), or the last valid iterate on failure
  bool converged = false; //!< the iteration stopped on its convergence test
  int iterations = 0;     //!< Levenberg-Marquardt steps computed (accepted or rejected)
  double rms = 0.0; //!< sqrt(mean squared distance of each point to its ellipse point);
                    //!< 0 when the fit was not attempted
};

/** \brief Algebraic circle fit of Taubin (1991), solved by Newton's method on its
 *  characteristic polynomial as in Chernov's reference implementation.
 *
 * Unlike the Kasa fit (which shrinks circles fitted to short arcs) Taubin's normalisation
 * makes the fit nearly unbiased on arcs, so it is a good start for the geometric fits.
 * \param[in] points #P planar points, #P >= 3 distinct, not all collinear
 * \param[out] center the centre of the fitted circle
 * \param[out] radius its radius (> 0)
 * \return false (outputs untouched) for too few, non-finite or collinear points */
bool
fitCircleAlgebraic(const std::vector<Eigen::Vector2d>& points,
                   Eigen::Vector2d& center,
                   double& radius);

/** \brief Geometric circle fit: minimises sum_i (|p_i - c| - r)^2 by Gauss-Newton with
 *  Levenberg-Marquardt damping.
 * \param[in] points #P planar points, #P >= 3 distinct, not all collinear
 * \param[in] initial_center start centre (e.g. from fitCircleAlgebraic())
 * \param[in] initial_radius start radius (> 0)
 * \param[out] center the fitted centre
 * \param[out] radius the fitted radius (> 0)
 * \param[in] max_iterations cap on the damped Gauss-Newton steps (>= 1)
 * \return true when the iteration converged to a finite circle; false (outputs untouched)
 *  on degenerate input, divergence or when max_iterations was reached */
bool
fitCircleGeometric(const std::vector<Eigen::Vector2d>& points,
                   const Eigen::Vector2d& initial_center,
                   double initial_radius,
                   Eigen::Vector2d& center,
                   double& radius,
                   int max_iterations = 50);

/** \brief Geometric ellipse fit of Gander, Golub and Strebel (1994, BIT 34), parametric form.
 *
 * Minimises sum_i |p_i - (c + R(angle) [a cos phi_i, b sin phi_i])|^2 over the ellipse
 * (c, angle, a, b) and one phase phi_i per point, i.e. the sum of squared orthogonal
 * distances (at the optimum every p_i - e(phi_i) is normal to the ellipse). Each step is
 * a Levenberg-Marquardt damped Gauss-Newton step computed by computeEllipseFitStep(), which
 * eliminates the phases, so the cost is linear in #P. The initial phases are the angles
 * of the points in the frame of the initial ellipse; before the cost of a trial step is
 * compared, a few Newton steps per point move its phases on to the exact foot points, so
 * the damped iteration follows the orthogonal distances themselves. The damping follows
 * Nielsen's rule. Coordinates are centred and scaled internally, so the result does not
 * depend on the units.
 * \param[in] points #P planar points, #P >= 5 distinct, not all collinear
 * \param[in] initial start ellipse (a > 0, b > 0), e.g. a fitted circle
 * \param[out] result the fit; result.converged says whether it converged
 * \param[in] max_iterations cap on the damped Gauss-Newton steps (>= 1)
 * \return result.converged: false on degenerate input, when b collapses towards 0 or the
 *  axes or centre run away (over 1000 times the extent of the points), or when
 *  max_iterations was reached. Every field of result stays finite. */
bool
fitEllipseGeometric(const std::vector<Eigen::Vector2d>& points,
                    const Ellipse2D& initial,
                    EllipseFitResult& result,
                    int max_iterations = 50);

/** \brief One damped Gauss-Newton step of the parametric ellipse fit, phases eliminated.
 *
 * With z = (c_x, c_y, angle, a, b), residuals r_i = p_i - (c + R(angle) [a cos phi_i,
 * b sin phi_i]) and J the 2#P by (#P + 5) Jacobian of the model with respect to
 * (phi_1..phi_#P, z), solves
 *   (J^T J + damping diag(J^T J)) [delta_phases; delta] = J^T r.
 * J^T J is an arrow matrix (diagonal phase block, 5 dense columns), so the phases are
 * eliminated by the Schur complement: a 5x5 solve plus O(#P) work.
 * \param[in] points #P planar points
 * \param[in] ellipse the current ellipse (a and b nonzero; a >= b is not required)
 * \param[in] phases #P current phases phi_i
 * \param[in] damping Marquardt's lambda (>= 0; 0 gives the plain Gauss-Newton step)
 * \param[out] delta step of (c_x, c_y, angle, a, b)
 * \param[out] delta_phases #P steps of the phases
 * \return false when the sizes differ or the reduced 5x5 system is not positive definite
 *  (e.g. a circle, whose angle is free, with damping 0) */
bool
computeEllipseFitStep(const std::vector<Eigen::Vector2d>& points,
                      const Ellipse2D& ellipse,
                      const std::vector<double>& phases,
                      double damping,
                      Eigen::Matrix<double, 5, 1>& delta,
                      std::vector<double>& delta_phases);

} // namespace l1skeleton
} // namespace pcl
