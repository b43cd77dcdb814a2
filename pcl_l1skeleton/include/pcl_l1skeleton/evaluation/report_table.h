/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/evaluation/skeleton_metrics.h>

#include <limits>
#include <string>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
/** \brief value with the given number of decimals; "n/a" for NaN, "inf" or "-inf" for the
 *  infinities (a table cell, never a printf of NaN that differs by platform). */
std::string
fixedDecimals(double value, int decimals);

/** \brief "got/truth": a count found beside the true one, as the report's and the
 *  benchmark's tables show components, loops, junctions and ends. */
std::string
gotOfTrue(int got, int truth);

/** \brief One synthetic case of the quality report: a shape, a degradation, the scores of
 *  its skeleton and what the run cost. */
struct SyntheticCase
{
  std::string shape;       //!< shape name (synthetic::shapeName)
  std::string degradation; //!< degradation preset name
  /** \brief False when no skeleton came out (the run failed or crashed): the case fails. */
  bool ran = false;
  std::string error; //!< why the run failed, when !ran
  SkeletonMetrics metrics; //!< evaluate() against the true centerline, when ran
  /** \brief unseenFraction() of the true centerline in the case's scan (NaN when not
   *  measured): the part no skeleton made from the data can cover. */
  double unseen = std::numeric_limits<double>::quiet_NaN();
  double seconds = 0.0;    //!< wall time of the skeletonization
  double peak_mib = 0.0;   //!< peak resident memory of the run
  std::string picture;     //!< path of its picture relative to the report, empty for none
};

/** \brief One real scan of the quality report: no truth, only what the skeleton is. */
struct ScanCase
{
  std::string name;        //!< file name
  bool ran = false;        //!< false when no skeleton came out
  std::string error;       //!< why, when !ran
  long long points = 0;    //!< points read
  int nodes = 0, edges = 0, branches = 0, junctions = 0, ends = 0, loops = 0, components = 0;
  double seconds = 0.0;
  double peak_mib = 0.0;
  std::string picture;
};

/** \brief Whether a case passes: it ran and passes() accepts its metrics.
 * \param[in] c the case
 * \param[out] why when not null: the failed conditions, or the run's error (empty on a pass)
 * \return true on a pass */
bool
casePasses(const SyntheticCase& c, std::string* why);

/** \brief The Markdown table header of the synthetic cases (two lines, each ending in '\n'):
 *  shape, degradation, result, coverage, unseen, precision, centring median, centring p95,
 *  components, loops, junctions, ends (each "got/true"), time s, peak MiB, picture. */
std::string
syntheticTableHeader();

/** \brief One row of that table, ending in '\n': "pass" or "FAIL" by casePasses; fractions
 *  with 3 decimals, time with 2, memory with 1; "n/a" for what is NaN or was not measured;
 *  the picture as a Markdown link, "-" when there is none. */
std::string
syntheticTableRow(const SyntheticCase& c);

/** \brief For a case whose scan left a measurable part of the truth unseen (unseen of 0.005
 *  or more): "; 0.135 of the true centerline has no scan data (coverage at most about
 *  0.865)", to follow its failure reasons; empty otherwise. */
std::string
unseenNote(const SyntheticCase& c);

/** \brief The Markdown table header of the real scans: scan, points, nodes, edges,
 *  branches, junctions, ends, loops, components, time s, peak MiB, picture. */
std::string
scanTableHeader();

/** \brief One row of that table, ending in '\n' (counts "n/a" when the run failed). */
std::string
scanTableRow(const ScanCase& c);

/** \brief The counts of the summary line. */
struct ReportSummary
{
  int passed = 0, total = 0;
  /** \brief The cases of the clean and noise presets: the defects the method must handle. */
  int clean_noise_passed = 0, clean_noise_total = 0;
  /** \brief Median over the cases of their centring median (the mean of the two middle
   *  values for an even count), among the finite ones; NaN when there is none. */
  double median_centring = 0.0;
};

/** \brief Count the passes (casePasses) and take the median centring. */
ReportSummary
summarize(const std::vector<SyntheticCase>& cases);

/** \brief "Passed X of Y; clean+noise passed A of B; median centring error M." */
std::string
summaryLine(const ReportSummary& summary);

} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
