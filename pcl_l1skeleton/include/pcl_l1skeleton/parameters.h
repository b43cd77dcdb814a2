/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <cstdint>
#include <string>

namespace pcl
{
namespace l1skeleton
{
/** \brief Attraction weight of the contraction step. */
enum class AttractionWeight : std::uint8_t
{
  L1Median = 0,    //!< alpha = theta(r) / r, the paper's localized L1-median (Eq. 4); default
  GaussianMean = 1 //!< alpha = theta(r), the Gaussian mean of the authors' program
};

/** \brief Every parameter of the method, with the defaults of the paper (Table 1).
 *
 * Every distance is either derived from the input (h0 from the bounding-box diagonal and
 * the number of points) or given as a ratio of h0 or h, so that the same defaults work
 * whatever the units of the input: the user never rescales the cloud.
 */
struct Parameters
{
  /** \brief mu of Eq. (4): strength of the conditional repulsion, in [0, 0.5). */
  double mu = 0.35;
  /** \brief Initial neighbourhood radius h0 in input units; 0 selects the paper's
   *  h0 = initial_radius_factor * d_bb / cbrt(|Q|). */
  double initial_radius = 0.0;
  /** \brief The factor c of h0 = c d_bb / cbrt(|Q|): 2 in the paper, 1 for fine structure. */
  double initial_radius_factor = 2.0;
  /** \brief Growth of the radius per stage as a ratio of h0: dh = growth_ratio * h0 (0.5). */
  double growth_ratio = 0.5;
  /** \brief Floor on the relative growth of the radius per stage: h_{k+1} is at least
   *  (1 + min_relative_growth) h_k (0.25; 0 is the paper's h_k = h0 + k dh). With the
   *  defaults the first four radii are the paper's (h0 to 2.5 h0); after them the paper's
   *  steps would shrink below a quarter of h, and many stages at nearly one radius turn
   *  the thick parts of large scans into spurs (nextStageRadius). */
  double min_relative_growth = 0.25;
  /** \brief Support of the density weights as a ratio of h0: h_d = density_radius_ratio * h0. */
  double density_radius_ratio = 0.5;
  /** \brief K of Section 4.2: sigma is smoothed over the K nearest samples (5), at the
   *  paper's sample ratio; where min_sample_count adds samples, K grows with them, up to
   *  twice this (sigmaSmoothingK). */
  int sigma_smoothing_k = 5;
  /** \brief Smoothed sigma above which a sample is a branch candidate (0.9). */
  double branch_threshold = 0.9;
  /** \brief Tracing accepts the next sample while cos(angle(x_i x_{i-1}, x_i x_{i+1})) is at
   *  most this value (-0.9): the branch must be nearly straight from sample to sample. */
  double tracing_cosine = -0.9;
  /** \brief A trace becomes a branch when it has at least this many samples (5). */
  int min_branch_size = 5;
  /** \brief Number of samples; 0 selects sample_ratio (ratioSamples()). */
  int sample_count = 0;
  /** \brief Fraction of the input drawn as samples when sample_count is 0 (5%, Fig. 5), up
   *  to 40,000 points; above, the samples grow as |Q|^(2/3), which keeps as many samples
   *  in a neighbourhood of h0 as at 40,000 points (ratioSamples() in
   *  common/sample_budget.h): 3684 at 100,000 points, 17,100 at a million instead of
   *  50,000. */
  double sample_ratio = 0.05;
  /** \brief Lower bound on the number of samples when the ratio gives fewer (never more
   *  than the input); it matters below 40,000 points. A skeleton needs samples along every
   *  branch and across the sparse side of a scan whatever the number of points: with 5% of
   *  20,000 points (1000), nonuniform and one-view scans lose their thin or sparse parts. */
  int min_sample_count = 2000;
  /** \brief Cap on the contraction iterations at one neighbourhood size (20; with the
   *  default relaxation they leave the samples about as near the fixed points of Eq. (4)
   *  as 30 plain steps do). */
  int max_iterations_per_stage = 20;
  /** \brief A stage has converged when the mean step of Eq. (4) over the contracting
   *  samples (their movement in one iteration, divided by the relaxation) falls below
   *  convergence_tolerance * h. */
  double convergence_tolerance = 1e-3;
  /** \brief Over-relaxation omega of the contraction step, in [1, 2): each iteration moves a
   *  sample omega times the step of Eq. (4), x^{k+1} = x^k + omega (T(x^k) - x^k), where
   *  T(x^k) is the right-hand side of Eq. (4). The fixed points, the L1-medians of the local
   *  neighbourhoods, are those of Eq. (4); only the way there is shorter. Eq. (4) is a
   *  Weiszfeld (mean-shift) iteration, whose steps shrink as a sample nears its median, and
   *  an over-relaxed Weiszfeld step with omega in [1, 2] still decreases the L1 energy
   *  (Ostresh 1978). 1 is the paper's iteration; with 1.5 (the default) the mean step of
   *  Eq. (4) after 20 iterations is about what it is after 30 of the paper's (README,
   *  "Over-relaxation"; contractAtRadius). */
  double relaxation = 1.5;
  /** \brief Cap on the number of neighbourhood sizes; the radius also never grows past the
   *  bounding-box diagonal. */
  int max_stages = 60;
  /** \brief Weigh input points by 1/d_j (Section 4.3). */
  bool density_weighting = true;
  /** \brief Re-center branches by ellipse fitting in the normal plane (Section 4.4). */
  bool recentering = true;
  /** \brief The attraction weight of the contraction step. */
  AttractionWeight attraction_weight = AttractionWeight::L1Median;
  /** \brief Seed of the random sampling: the same seed gives the same skeleton. */
  std::uint64_t seed = 0;
  /** \brief Threads for the parallel loops; 0 uses all cores. Results do not depend on it. */
  int threads = 0;

  /** \brief Check every parameter. Returns an empty string when all are valid, else a
   *  message naming the first bad parameter and its allowed range. */
  std::string
  validate() const;
};

} // namespace l1skeleton
} // namespace pcl
