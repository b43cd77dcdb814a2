/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>

#include <limits>
#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
/** \brief How a skeleton is compared with its ground truth. */
struct MetricsOptions
{
  /** \brief A point is within tolerance of the truth when its distance to the true
   *  centerline is at most tolerance_factor times the local radius of the truth (finite,
   *  >= 0): the tube radius at the closest truth point, or where the point lies in several
   *  tubes scaled by tolerance_factor (at joints), the largest of their radii. */
  double tolerance_factor = 1.0;
  /** \brief Edges of both graphs are sampled every sample_spacing_ratio times the median
   *  truth node radius (the upper middle value for an even count) (finite, > 0); never
   *  finer than a million samples for both graphs together. */
  double sample_spacing_ratio = 0.25;
};

/** \brief Scores of a skeleton against a ground-truth centerline graph.
 *
 * Lengths are in input units; fractions are of length, measured on samples at the midpoints
 * of equal pieces of every edge (so their error is at most one piece per transition between
 * inside and outside the tolerance). Graph counts use the edges whose two indices are valid
 * and distinct, each undirected edge once; lengths and distances use those of them with
 * finite end points. Centring is NaN when the skeleton has no length, and infinite for a
 * sample off a part of the truth whose radius is 0.
 */
struct SkeletonMetrics
{
  /** \brief Fraction of the true centerline length within tolerance of the skeleton
   *  (tolerance from the local radius there); 0 without skeleton or truth length. */
  double coverage = 0.0;
  /** \brief Fraction of the skeleton length within tolerance of the truth (tolerance from
   *  the local radius there): with tolerance_factor 1, the part inside the union of the
   *  tubes; 0 without skeleton or truth length. */
  double precision = 0.0;
  /** \brief Length-weighted median and 95th percentile, over the skeleton, of the distance
   *  to the true centerline divided by the local radius (tolerance_factor 1). */
  double centring_median = std::numeric_limits<double>::quiet_NaN();
  double centring_p95 = std::numeric_limits<double>::quiet_NaN();
  /** \brief Skeleton graph: connected components (isolated nodes included), independent
   *  loops (#E - #V + components), junctions (nodes of degree >= 3, those closer than the
   *  local truth radius counted once) and ends (nodes of degree 1). */
  int components = 0;
  int loops = 0;
  int junctions = 0;
  int ends = 0;
  /** \brief The same counts for the truth graph. */
  int truth_components = 0;
  int truth_loops = 0;
  int truth_junctions = 0;
  int truth_ends = 0;
  /** \brief Total edge lengths. */
  double skeleton_length = 0.0;
  double truth_length = 0.0;
};

/** \brief Least coverage and precision for passes(). */
constexpr double kPassMinCoverage = 0.9;
constexpr double kPassMinPrecision = 0.9;

/** \brief Check options against the ranges MetricsOptions states.
 * \param[in] options the options to check
 * \param[out] why when not null: which option is wrong and why (empty when valid)
 * \return true when evaluate() can use them */
bool
validOptions(const MetricsOptions& options, std::string* why);

/** \brief Score a skeleton against a ground-truth graph.
 *
 * Distances are exact point-to-segment distances from edge samples to the other graph's
 * edges. The truth radius along a truth edge is interpolated linearly between its nodes'
 * node_radius (taken as 0 when node_radius does not have one value per node, or for a
 * value that is negative or not finite): a truth without radii has tolerance 0. Where tubes
 * overlap, the local radius is that of the thickest tube containing the point: the shape
 * is that thick there, and its medial axis does not follow the axis of a thin tube inside
 * a thick one (an arm's axis inside the torso), so neither does the tolerance. Junctions
 * closer to each other than the truth radius at either of them (the local radius for a
 * skeleton junction, the node's own radius for a truth junction) are merged, by
 * union-find so that chains merge too, and a merged group counts once.
 * \param[in] skeleton the skeleton to judge (may be empty)
 * \param[in] truth the true centerline, node_radius holding the tube radius
 * \param[in] options tolerance and sampling; when !validOptions(options), the graph counts
 *  and lengths are computed and coverage, precision and centring are NaN
 * \return the metrics */
SkeletonMetrics
evaluate(const CurveSkeleton& skeleton, const CurveSkeleton& truth, const MetricsOptions& options);

/** \brief The quality report's pass rule: one component when the truth has one, as many
 *  loops as the truth, coverage >= kPassMinCoverage and precision >= kPassMinPrecision.
 * \param[in] metrics the result of evaluate()
 * \param[out] why when not null: every failed condition with its values, "; "-separated
 *  (empty on a pass)
 * \return true when every condition holds */
bool
passes(const SkeletonMetrics& metrics, std::string* why);

} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
