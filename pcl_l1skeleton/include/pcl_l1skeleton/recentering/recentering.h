/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Settings of the re-centering of one skeleton node (Section 4.4).
 *
 * Every distance is a ratio of the caller's local scale h (the current neighbourhood
 * radius, about the tube radius or larger), so the defaults hold in any units. */
struct RecenteringOptions
{
  /** \brief Input points within search_ratio * h of the node are candidates (2.0): wide
   *  enough to reach the far side of a tube of radius h from a node that is off-centre. */
  double search_ratio = 2.0;
  /** \brief Candidates within slab_ratio * h of the plane P_x are projected onto it (0.25):
   *  thin enough that a curved branch still cuts an ellipse, thick enough for many points. */
  double slab_ratio = 0.25;
  /** \brief Fewest projected points for a fit to be accepted (12; an ellipse has 5 unknowns). */
  int min_points = 12;
  /** \brief Largest accepted ratio a / b of the fitted ellipse (3.0): longer ellipses are
   *  usually fits to a flat patch or to two branches at once. */
  double max_axis_ratio = 3.0;
  /** \brief Largest accepted move |c - x| as a ratio of h (1.0): the contraction already
   *  put x inside the tube, so a centre farther away belongs to something else. */
  double max_shift_ratio = 1.0;
  /** \brief Largest accepted RMS distance of the points to the fit, as a ratio of the
   *  minor semi-axis b (or of the circle radius) (0.15). */
  double max_rms_ratio = 0.15;
  /** \brief Outlier trimming (3.0; 0 turns it off). When no fit of the whole cross-section
   *  is accepted, the points farther from its circle than trim_factor robust standard
   *  deviations of the residuals (1.4826 times their median absolute value) are dropped and
   *  a circle is fitted once more to the rest, when at least half of the section remains.
   *  Scanner outliers in the slab raise the RMS of a least-squares fit past max_rms_ratio
   *  even where the tube's own points fit well: on a one-sided 20K torus scan with noise
   *  and 5% outliers, 83 of its 93 fits were rejected and the skeleton stayed on the seen
   *  side (centring error 0.72 of the radius). */
  double trim_factor = 3.0;
  /** \brief Largest accepted standard deviation of the centre of a trimmed fit, as a ratio of
   *  its radius (0.04). It is computed from the Gauss-Newton normal equations of the circle
   *  and the residual variance. Noise of a fifth of the radius on a half-arc (thin rods
   *  scanned from one side) leaves the centre undetermined: a trimmed fit there drifts by
   *  most of a radius, and this test refuses it, as the RMS test refused the untrimmed one. */
  double max_center_std_ratio = 0.04;
  /** \brief The ellipse is fitted only where the section's circle fits to an RMS of at most
   *  this ratio of its radius (0.2; infinity: always). The ellipse's geometric fit
   *  (a phase per point, each projected anew at every step) costs tens of times the
   *  circle's, and where the circle misses by more (the noise of a thin tube, a section
   *  over two tubes) it crawls and is refused: none of the 260 such fits measured on the
   *  noisy scans was accepted (the README gives the figures). */
  double max_ellipse_circle_rms_ratio = 0.2;
  /** \brief Largest RMS residual, as a ratio of the radius, of a noisy circle (0.3): when no
   *  fit above is accepted, the circle of the whole cross-section is still taken when its
   *  RMS is at most this, its centre is well determined (max_center_std_ratio) and the
   *  circle is the right model for the section (max_lack_of_fit). A scanner's noise is a
   *  fixed fraction of the scan's size, so on thin tubes it is a fifth of the radius or
   *  more, above max_rms_ratio: on the noisy synthetic scans of the 20K report (star,
   *  ladder, figure, cube), every such fit was refused and the skeleton kept the
   *  contraction's 0.15 radii of centring error. 0 turns this off. */
  double max_noisy_rms_ratio = 0.3;
  /** \brief Largest accepted circleSectorLackOfFit of a noisy circle (3.5): a circle over two
   *  tubes near a junction has an RMS as low as a noisy tube's, but its residuals run in
   *  sectors (on a clean Y, such fits moved nodes off the axis when only the RMS and the
   *  centre were tested). */
  double max_lack_of_fit = 3.5;
  /** \brief Cap on the Gauss-Newton steps of each fit (100). */
  int max_iterations = 100;
  /** \brief Most projected points a fit uses (256, >= min_points): a denser section is
   *  thinned to a fixed pseudo-random subset (chosen by point index, so independent of
   *  the search order). Five unknowns are fitted far below this count's noise level, and
   *  the cost of a node stays bounded however dense the scan. */
  int max_points = 256;

  /** \brief Check every option. Returns an empty string when all are valid, else a message
   *  naming the first bad option and its allowed range. */
  std::string
  validate() const;
};

/** \brief Sort point indices, and keep only max_points of them when there are more: those
 *  of lowest fixed pseudo-random rank, so the subset depends on which indices are present
 *  but not on their order.
 *  \param[in,out] indices the points of a cross-section; sorted on return
 *  \param[in] max_points the most to keep */
void
thinSection(std::vector<int>& indices, std::size_t max_points);

/** \brief A re-centered skeleton node. */
struct RecenteredNode
{
  Eigen::Vector3d position = Eigen::Vector3d::Zero(); //!< the fitted centre, or x
  /** \brief Thickness: sqrt(a b) of the accepted ellipse or the accepted circle's radius;
   *  without an accepted fit, the median distance of the projected points to x (0 when
   *  there are none). */
  double radius = 0.0;
  /** \brief True when a fit was accepted and position is its centre; false when position
   *  is x itself. */
  bool moved = false;
  /** \brief Radius of the circle fitted to the whole cross-section, whether it was accepted
   *  or not (0 when no circle was fitted). Where the contraction's radius of a node is too
   *  small for its fits (a tube scanned from one side), this is the caller's clue to fit
   *  again at a larger scale. */
  double section_radius = 0.0;
};

/** \brief Re-center one skeleton node by fitting an ellipse to the cross-section of the input
 *  around it (Huang et al. 2013, Section 4.4).
 *
 * The input points within options.search_ratio * local_scale of x whose distance to the
 * plane P_x (through x, normal to tangent) is below options.slab_ratio * local_scale are
 * projected onto P_x. A circle is fitted to them (Taubin's algebraic fit refined by the
 * geometric fit), then, where that circle's RMS is at most
 * options.max_ellipse_circle_rms_ratio * r, an ellipse by the geometric fit of Gander, Golub
 * and Strebel started from that circle. The ellipse centre is taken when the fit converged
 * on at least options.min_points points with a / b <= options.max_axis_ratio, a shift
 * |c - x| <= options.max_shift_ratio * local_scale and an RMS residual <=
 * options.max_rms_ratio * b;
 * otherwise the circle centre, under the same tests (with a = b = r). When neither is
 * accepted, the points far from the circle are trimmed (options.trim_factor) and the circle
 * fitted to the rest is taken under the same tests, when its centre is well determined
 * (options.max_center_std_ratio). Last, the untrimmed circle is taken when it passes the
 * shift test with an RMS of at most options.max_noisy_rms_ratio * r, a well determined centre
 * and no lack of fit (circleSectorLackOfFit <= options.max_lack_of_fit): a tube whose noise
 * is large for its radius. Otherwise x stays.
 * Fitting a centre instead of taking a median is what corrects nodes where one side of
 * the surface is missing (a single scanner view), since an arc fixes its centre.
 * \param[in] x the node position
 * \param[in] tangent the branch direction at x (any nonzero length)
 * \param[in] local_scale the caller's neighbourhood radius h (> 0)
 * \param[in] cloud the input points Q
 * \param[in] search radius search over cloud (indices into cloud)
 * \param[in] options the settings, see RecenteringOptions
 * \return the node; position = x and moved = false when nothing was accepted or an
 *  argument is invalid (reported with PCL_ERROR). Deterministic: the result depends on the
 *  set of neighbours only through their sorted indices. */
RecenteredNode
recenterNode(const Eigen::Vector3d& x,
             const Eigen::Vector3d& tangent,
             double local_scale,
             const Points& cloud,
             const NeighborSearch& search,
             const RecenteringOptions& options = RecenteringOptions());

} // namespace l1skeleton
} // namespace pcl
