/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * The report's Markdown rows: they parse back to the numbers they were made from, their
 * verdict is passes()'s, and the summary counts and median agree with the cases.
 */
#include <pcl_l1skeleton/evaluation/report_table.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace evaluation = pcl::l1skeleton::evaluation;
using evaluation::SyntheticCase;

namespace
{
/** The cells of one Markdown table line "| a | b |", trimmed. */
std::vector<std::string>
cells(const std::string& line)
{
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  std::getline(in, cell, '|'); // before the first bar
  while (std::getline(in, cell, '|')) {
    const std::size_t first = cell.find_first_not_of(' ');
    const std::size_t last = cell.find_last_not_of(" \n");
    out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!out.empty() && out.back().empty())
    out.pop_back(); // after the last bar
  return out;
}

std::vector<std::string>
lines(const std::string& text)
{
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line))
    out.push_back(line);
  return out;
}

SyntheticCase
makeCase(std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(0, 3);
  SyntheticCase c;
  c.shape = "y";
  c.degradation = "noise";
  c.ran = true;
  // Near the pass thresholds half of the time, so that both verdicts come up.
  c.metrics.coverage = 0.8 + 0.2 * unit(rng);
  c.metrics.precision = 0.8 + 0.2 * unit(rng);
  c.metrics.centring_median = unit(rng);
  c.metrics.centring_p95 = 1.0 + unit(rng);
  c.metrics.components = 1 + count(rng) / 3;
  c.metrics.truth_components = 1;
  c.metrics.loops = count(rng) / 2;
  c.metrics.truth_loops = count(rng) / 2;
  c.metrics.junctions = count(rng);
  c.metrics.truth_junctions = count(rng);
  c.metrics.ends = count(rng);
  c.metrics.truth_ends = count(rng);
  c.seconds = 10.0 * unit(rng);
  c.peak_mib = 500.0 * unit(rng);
  c.unseen = 0.2 * unit(rng);
  return c;
}

double
parsed(const std::string& cell)
{
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  EXPECT_EQ(end, cell.c_str() + cell.size()) << "not a number: '" << cell << "'";
  return value;
}
} // namespace

TEST(ReportTable, HeaderHasARuleOfTheSameWidth)
{
  for (const std::string& header :
       {evaluation::syntheticTableHeader(), evaluation::scanTableHeader()}) {
    const std::vector<std::string> rows = lines(header);
    ASSERT_EQ(rows.size(), 2u);
    const auto names = cells(rows[0]), rule = cells(rows[1]);
    EXPECT_EQ(names.size(), rule.size());
    for (const std::string& r : rule)
      EXPECT_TRUE(r == "---" || r == "---:") << r;
  }
}

TEST(ReportTable, SyntheticRowParsesBackAndCarriesThePassRule)
{
  const std::size_t columns = cells(lines(evaluation::syntheticTableHeader())[0]).size();
  std::mt19937_64 rng(7);
  int passed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    SyntheticCase c = makeCase(rng);
    c.picture = trial % 2 ? "pictures/y_noise.png" : "";
    const std::string row = evaluation::syntheticTableRow(c);
    ASSERT_EQ(row.back(), '\n');
    const std::vector<std::string> cell = cells(row);
    ASSERT_EQ(cell.size(), columns) << row;
    const evaluation::SkeletonMetrics& m = c.metrics;
    EXPECT_EQ(cell[0], "y");
    EXPECT_EQ(cell[1], "noise");
    const bool pass = evaluation::passes(m, nullptr);
    passed += pass ? 1 : 0;
    EXPECT_EQ(cell[2], pass ? "pass" : "FAIL") << row;
    // Three decimals: within half a unit of the third.
    EXPECT_NEAR(parsed(cell[3]), m.coverage, 5e-4 + 1e-12);
    EXPECT_NEAR(parsed(cell[4]), c.unseen, 5e-4 + 1e-12);
    EXPECT_NEAR(parsed(cell[5]), m.precision, 5e-4 + 1e-12);
    EXPECT_NEAR(parsed(cell[6]), m.centring_median, 5e-4 + 1e-12);
    EXPECT_NEAR(parsed(cell[7]), m.centring_p95, 5e-4 + 1e-12);
    EXPECT_EQ(cell[8], std::to_string(m.components) + "/" + std::to_string(m.truth_components));
    EXPECT_EQ(cell[9], std::to_string(m.loops) + "/" + std::to_string(m.truth_loops));
    EXPECT_EQ(cell[10], std::to_string(m.junctions) + "/" + std::to_string(m.truth_junctions));
    EXPECT_EQ(cell[11], std::to_string(m.ends) + "/" + std::to_string(m.truth_ends));
    EXPECT_NEAR(parsed(cell[12]), c.seconds, 5e-3 + 1e-12);
    EXPECT_NEAR(parsed(cell[13]), c.peak_mib, 5e-2 + 1e-12);
    EXPECT_EQ(cell[14], c.picture.empty() ? "-" : "[png](" + c.picture + ")");
  }
  EXPECT_GT(passed, 10);
  EXPECT_LT(passed, 190);
}

TEST(ReportTable, MissingValuesAndFailedRuns)
{
  SyntheticCase c;
  c.shape = "cube";
  c.degradation = "all";
  c.ran = true;
  c.metrics.coverage = 1.0;
  c.metrics.precision = 1.0;
  c.metrics.components = c.metrics.truth_components = 1;
  // An empty skeleton has no centring.
  c.metrics.centring_median = c.metrics.centring_p95 = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> cell = cells(evaluation::syntheticTableRow(c));
  EXPECT_EQ(cell[4], "n/a"); // unseen, not measured
  EXPECT_EQ(cell[6], "n/a");
  EXPECT_EQ(cell[7], "n/a");

  // A crashed run fails, whatever its metrics say, with its error as the reason.
  c.ran = false;
  c.error = "the child process was killed by signal 11 (Segmentation fault)";
  std::string why;
  EXPECT_FALSE(evaluation::casePasses(c, &why));
  EXPECT_EQ(why, c.error);
  cell = cells(evaluation::syntheticTableRow(c));
  EXPECT_EQ(cell[2], "FAIL");
  for (int k = 3; k <= 12; ++k)
    EXPECT_EQ(cell[k], "n/a") << k;

  evaluation::ScanCase s;
  s.name = "corn.ply";
  s.points = 62890;
  s.ran = true;
  s.nodes = 120;
  s.edges = 119;
  s.components = 1;
  cell = cells(evaluation::scanTableRow(s));
  ASSERT_EQ(cell.size(), cells(lines(evaluation::scanTableHeader())[0]).size());
  EXPECT_EQ(cell[0], "corn.ply");
  EXPECT_EQ(cell[1], "62890");
  EXPECT_EQ(cell[2], "120");
  EXPECT_EQ(cell[3], "119");
  EXPECT_EQ(cell[8], "1");
  s.ran = false;
  cell = cells(evaluation::scanTableRow(s));
  EXPECT_EQ(cell[2], "n/a");
  EXPECT_EQ(cell[9], "n/a");
}

TEST(ReportTable, UnseenNoteOnlyWhereThePartIsMeasurable)
{
  SyntheticCase c;
  EXPECT_EQ(evaluation::unseenNote(c), ""); // not measured
  c.unseen = 0.0;
  EXPECT_EQ(evaluation::unseenNote(c), "");
  c.unseen = 0.004;
  EXPECT_EQ(evaluation::unseenNote(c), "");
  c.unseen = 0.135;
  EXPECT_EQ(evaluation::unseenNote(c),
            "; 0.135 of the true centerline has no scan data (coverage at most about 0.865)");
}

TEST(ReportTable, SummaryCountsAndMedian)
{
  std::mt19937_64 rng(11);
  const std::vector<std::string> presets{"clean", "noise", "outliers", "missing", "nonuniform", "all"};
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<SyntheticCase> cases;
    const int n = 1 + trial % 13;
    int passed = 0, cn_passed = 0, cn_total = 0;
    std::vector<double> centring;
    for (int i = 0; i < n; ++i) {
      SyntheticCase c = makeCase(rng);
      c.degradation = presets[static_cast<std::size_t>(i) % presets.size()];
      c.ran = i % 5 != 4;
      if (i % 7 == 3)
        c.metrics.centring_median = std::numeric_limits<double>::quiet_NaN();
      const bool pass = c.ran && evaluation::passes(c.metrics, nullptr);
      const bool cn = c.degradation == "clean" || c.degradation == "noise";
      passed += pass;
      cn_total += cn;
      cn_passed += cn && pass;
      if (c.ran && std::isfinite(c.metrics.centring_median))
        centring.push_back(c.metrics.centring_median);
      cases.push_back(c);
    }
    const evaluation::ReportSummary s = evaluation::summarize(cases);
    EXPECT_EQ(s.total, n);
    EXPECT_EQ(s.passed, passed);
    EXPECT_EQ(s.clean_noise_total, cn_total);
    EXPECT_EQ(s.clean_noise_passed, cn_passed);
    // The median by counting: as many values below as above.
    if (centring.empty()) {
      EXPECT_TRUE(std::isnan(s.median_centring));
      continue;
    }
    int below = 0, above = 0;
    for (const double v : centring) {
      below += v < s.median_centring;
      above += v > s.median_centring;
    }
    EXPECT_EQ(below, above) << "n = " << centring.size();
    if (centring.size() % 2 == 1) {
      bool found = false;
      for (const double v : centring)
        found = found || v == s.median_centring;
      EXPECT_TRUE(found) << "an odd count's median is one of the values";
    }
  }
}

TEST(ReportTable, SummaryLine)
{
  evaluation::ReportSummary s;
  s.passed = 30;
  s.total = 48;
  s.clean_noise_passed = 14;
  s.clean_noise_total = 16;
  s.median_centring = 0.0614;
  EXPECT_EQ(evaluation::summaryLine(s),
            "Passed 30 of 48; clean+noise passed 14 of 16; median centring error 0.061.");
}

TEST(ReportTable, CellFormatters)
{
  EXPECT_EQ(evaluation::fixedDecimals(0.8956, 3), "0.896");
  EXPECT_EQ(evaluation::fixedDecimals(1.0, 2), "1.00");
  EXPECT_EQ(evaluation::fixedDecimals(-2.5, 0), "-2");
  EXPECT_EQ(evaluation::fixedDecimals(std::numeric_limits<double>::quiet_NaN(), 3), "n/a");
  EXPECT_EQ(evaluation::fixedDecimals(std::numeric_limits<double>::infinity(), 3), "inf");
  EXPECT_EQ(evaluation::fixedDecimals(-std::numeric_limits<double>::infinity(), 1), "-inf");
  EXPECT_EQ(evaluation::gotOfTrue(3, 0), "3/0");
  EXPECT_EQ(evaluation::gotOfTrue(1, 1), "1/1");
}
