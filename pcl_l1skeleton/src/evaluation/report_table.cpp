/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/evaluation/report_table.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
std::string
fixedDecimals(double value, int decimals)
{
  if (std::isnan(value))
    return "n/a";
  if (std::isinf(value))
    return value > 0 ? "inf" : "-inf";
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

std::string
gotOfTrue(int got, int truth)
{
  return std::to_string(got) + "/" + std::to_string(truth);
}

namespace
{
std::string
link(const std::string& picture)
{
  return picture.empty() ? "-" : "[png](" + picture + ")";
}

std::string
row(const std::vector<std::string>& cells)
{
  std::string line = "|";
  for (const std::string& cell : cells)
    line += " " + cell + " |";
  return line + "\n";
}

/** \brief The header row and its rule: the first `words` columns left-aligned, the numbers
 *  after them right-aligned. */
std::string
header(const std::vector<std::string>& names, std::size_t words)
{
  std::string rule = "|";
  for (std::size_t i = 0; i < names.size(); ++i)
    rule += i < words ? " --- |" : " ---: |";
  return row(names) + rule + "\n";
}

bool
isCleanOrNoise(const std::string& degradation)
{
  return degradation == "clean" || degradation == "noise";
}
} // namespace

bool
casePasses(const SyntheticCase& c, std::string* why)
{
  if (!c.ran) {
    if (why)
      *why = c.error.empty() ? "no skeleton" : c.error;
    return false;
  }
  return passes(c.metrics, why);
}

std::string
syntheticTableHeader()
{
  return header({"shape", "degradation", "result", "coverage", "unseen", "precision",
                 "centring median", "centring p95", "components", "loops", "junctions", "ends",
                 "time s", "peak MiB", "picture"},
                3);
}

std::string
syntheticTableRow(const SyntheticCase& c)
{
  const SkeletonMetrics& m = c.metrics;
  const std::string result = casePasses(c, nullptr) ? "pass" : "FAIL";
  if (!c.ran)
    return row({c.shape, c.degradation, result, "n/a", "n/a", "n/a", "n/a", "n/a", "n/a", "n/a",
                "n/a", "n/a", "n/a", fixedDecimals(c.peak_mib, 1), link(c.picture)});
  return row({c.shape, c.degradation, result, fixedDecimals(m.coverage, 3),
              fixedDecimals(c.unseen, 3), fixedDecimals(m.precision, 3),
              fixedDecimals(m.centring_median, 3), fixedDecimals(m.centring_p95, 3),
              gotOfTrue(m.components, m.truth_components), gotOfTrue(m.loops, m.truth_loops),
              gotOfTrue(m.junctions, m.truth_junctions), gotOfTrue(m.ends, m.truth_ends),
              fixedDecimals(c.seconds, 2), fixedDecimals(c.peak_mib, 1), link(c.picture)});
}

std::string
unseenNote(const SyntheticCase& c)
{
  if (!(c.unseen >= 0.005))
    return "";
  return "; " + fixedDecimals(c.unseen, 3) +
         " of the true centerline has no scan data (coverage at most about " +
         fixedDecimals(1.0 - c.unseen, 3) + ")";
}

std::string
scanTableHeader()
{
  return header({"scan", "points", "nodes", "edges", "branches", "junctions", "ends", "loops",
                 "components", "time s", "peak MiB", "picture"},
                1);
}

std::string
scanTableRow(const ScanCase& c)
{
  const auto count = [&c](long long value) { return c.ran ? std::to_string(value) : "n/a"; };
  return row({c.name, std::to_string(c.points), count(c.nodes), count(c.edges),
              count(c.branches), count(c.junctions), count(c.ends), count(c.loops),
              count(c.components), c.ran ? fixedDecimals(c.seconds, 2) : "n/a", fixedDecimals(c.peak_mib, 1),
              link(c.picture)});
}

ReportSummary
summarize(const std::vector<SyntheticCase>& cases)
{
  ReportSummary summary;
  std::vector<double> centring;
  for (const SyntheticCase& c : cases) {
    const bool pass = casePasses(c, nullptr);
    ++summary.total;
    summary.passed += pass ? 1 : 0;
    if (isCleanOrNoise(c.degradation)) {
      ++summary.clean_noise_total;
      summary.clean_noise_passed += pass ? 1 : 0;
    }
    if (c.ran && std::isfinite(c.metrics.centring_median))
      centring.push_back(c.metrics.centring_median);
  }
  std::sort(centring.begin(), centring.end());
  const std::size_t n = centring.size();
  summary.median_centring = n == 0 ? std::numeric_limits<double>::quiet_NaN()
                            : n % 2 == 1 ? centring[n / 2]
                                         : 0.5 * (centring[n / 2 - 1] + centring[n / 2]);
  return summary;
}

std::string
summaryLine(const ReportSummary& s)
{
  return "Passed " + std::to_string(s.passed) + " of " + std::to_string(s.total) +
         "; clean+noise passed " + std::to_string(s.clean_noise_passed) + " of " +
         std::to_string(s.clean_noise_total) + "; median centring error " +
         fixedDecimals(s.median_centring, 3) + ".";
}

} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
