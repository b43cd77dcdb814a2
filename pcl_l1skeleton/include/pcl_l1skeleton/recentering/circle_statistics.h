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
/** \brief Median of the values: the middle one, or the mean of the two middle ones for an
 *  even count; 0 for none. */
double
median(std::vector<double> values);

/** \brief RMS of the geometric residuals |p - c| - r of the points about a circle (c, r);
 *  0 for no points. */
double
circleRms(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& center, double radius);

/** \brief The points whose residual ||p - c| - r| is at most factor robust standard
 *  deviations of all residuals, in their order.
 *
 * The robust standard deviation is 1.4826 times the median absolute residual: the standard
 * deviation for Gaussian residuals, unmoved by up to half of the points being outliers.
 * Used by the re-centering (Section 4.4) to drop the scanner outliers of a cross-section
 * before the circle is fitted again. */
std::vector<Eigen::Vector2d>
trimToCircle(const std::vector<Eigen::Vector2d>& points,
             const Eigen::Vector2d& center,
             double radius,
             double factor);

/** \brief Standard deviation, along its worst direction, of the centre of a geometric
 *  circle fit (c, r) to the points.
 *
 * The square root of the largest eigenvalue of the centre block of s^2 (J^T J)^-1, with J
 * the #P by 3 Jacobian of the residuals |p - c| - r in (c, r) and s^2 = sum r_i^2 / (#P - 3)
 * their variance: the first-order covariance of the least-squares estimate. A half-arc
 * whose noise is a large part of its radius pins the centre poorly, and this says by how
 * much. Infinite for 3 points or fewer, or when the normal equations are singular. */
double
circleCenterStd(const std::vector<Eigen::Vector2d>& points,
                const Eigen::Vector2d& center,
                double radius);

/** \brief Lack of fit of a circle (c, r) to the points, sector by sector: the largest
 *  |mean residual| over the eight 45-degree sectors around c that hold at least
 *  min_per_sector points, in units of that mean's standard error rms / sqrt(n), with rms the
 *  RMS residual of all the points.
 *
 * Where the circle is the right model, a sector's residuals are noise about 0, and this is
 * the largest of up to eight standard normal values (above 3.5 with a probability of about
 * 0.4%). Where it is not (a circle over two tubes beside a junction, round a flat patch, or
 * of the wrong size for its arc) the residuals run positive in some sectors and negative in
 * others, and the value grows with the square root of the point count. So it tells a noisy
 * section of a tube from a section of something else, which the RMS alone does not.
 * 0 when no sector holds min_per_sector points or the residuals are all 0. */
double
circleSectorLackOfFit(const std::vector<Eigen::Vector2d>& points,
                      const Eigen::Vector2d& center,
                      double radius,
                      int min_per_sector = 4);

} // namespace l1skeleton
} // namespace pcl
