/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * Smoke test of pcl_l1_skeleton_bench: it runs on a small scan and prints the table header
 * and a row whose cells agree with each other; a killed run and bad options are reported.
 * No timing is asserted: the machine's speed is not the program's property.
 */
#include <pcl_l1skeleton/parameters.h>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
const std::string kTool = std::string(PCL_L1SKELETON_TOOL_DIR) + "pcl_l1_skeleton_bench";

const std::vector<std::string> kColumns{
    "shape",       "points",        "runs",       "compute s", "cli s",         "core s",        "cpu s",
    "µs/point",    "density s",     "contraction s", "branches s", "graph s",    "recentering s",
    "other s",     "stages",        "iterations", "samples",   "peak MiB",      "bytes/point",
    "core MiB",    "coverage",      "precision",  "centring",  "length",        "components",
    "loops",       "junctions",     "ends",       "pass"};

struct ToolRun
{
  int status = -1;
  std::string out, err;
};

std::string
readText(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/** Runs the tool; its output goes to files of the running test's own folder, since ctest may
 *  run the tests of this file at the same time. */
ToolRun
runTool(const std::string& arguments)
{
  const fs::path folder = fs::path(PCL_L1SKELETON_TEST_TMP_DIR) /
                          ("bench_" + std::string(testing::UnitTest::GetInstance()
                                                      ->current_test_info()
                                                      ->name()));
  fs::create_directories(folder);
  const std::string out = (folder / "stdout.txt").string();
  const std::string err = (folder / "stderr.txt").string();
  const std::string command = "'" + kTool + "' " + arguments + " >'" + out + "' 2>'" + err + "'";
  ToolRun run;
  const int raw = std::system(command.c_str());
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.out = readText(out);
  run.err = readText(err);
  return run;
}

/** The cells of a Markdown table row "| a | b |", trimmed. */
std::vector<std::string>
cellsOf(const std::string& line)
{
  std::vector<std::string> cells;
  std::stringstream in(line.substr(1));
  std::string cell;
  while (std::getline(in, cell, '|')) {
    const std::size_t a = cell.find_first_not_of(' ');
    const std::size_t b = cell.find_last_not_of(' ');
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return cells;
}

/** The rows of the synthetic table whose first cell is the shape, as cells. */
std::vector<std::vector<std::string>>
rowsOf(const std::string& out, const std::string& shape)
{
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(out);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("| " + shape + " |", 0) == 0)
      rows.push_back(cellsOf(line));
  return rows;
}

double
number(const std::string& text)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  EXPECT_EQ(end, text.c_str() + text.size()) << "not a number: '" << text << "'";
  return v;
}

/** Figures printed with d decimals agree within half a unit of the last decimal of each. */
double
halfUnit(const std::string& text)
{
  const std::size_t dot = text.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
  return 0.5 * std::pow(10.0, -decimals);
}

TEST(BenchTool, PrintsTheHeaderAndAConsistentRow)
{
  const ToolRun run = runTool("--sizes 2000 --shapes torus --repeat 1 --threads 1 --no-data");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("pcl_l1_skeleton_bench --sizes 2000 --shapes torus --repeat 1 "
                         "--threads 1 --no-data"),
            std::string::npos)
      << "the command line is echoed";

  std::string header;
  std::stringstream in(run.out);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("| shape |", 0) == 0)
      header = line;
  ASSERT_FALSE(header.empty()) << run.out;
  EXPECT_EQ(cellsOf(header), kColumns);

  const auto rows = rowsOf(run.out, "torus");
  ASSERT_EQ(rows.size(), 1u) << run.out;
  const std::vector<std::string>& r = rows[0];
  ASSERT_EQ(r.size(), kColumns.size()) << run.out;
  EXPECT_EQ(r[1], "2000");
  EXPECT_EQ(r[2], "1");
  const auto cell = [&](const std::string& column) {
    for (std::size_t i = 0; i < kColumns.size(); ++i)
      if (kColumns[i] == column)
        return r[i];
    ADD_FAILURE() << "no column " << column;
    return std::string();
  };
  const double compute = number(cell("compute s"));
  EXPECT_GT(compute, 0.0);
  EXPECT_GT(number(cell("cli s")), 0.0) << "the command-line tool is timed by default";
  EXPECT_EQ(run.out.find("wrote another graph"), std::string::npos)
      << "the tool writes the graph that compute returns";
  EXPECT_GT(number(cell("core s")), 0.0);
  EXPECT_GT(number(cell("cpu s")), 0.0);
  EXPECT_NEAR(number(cell("µs/point")), 1e6 * compute / 2000.0,
              halfUnit(cell("µs/point")) + 1e6 * halfUnit(cell("compute s")) / 2000.0);
  double phases = 0.0;
  for (const char* phase : {"density s", "contraction s", "branches s", "graph s",
                            "recentering s", "other s"}) {
    const double t = number(cell(phase));
    EXPECT_GE(t, 0.0) << phase;
    phases += t;
  }
  // The phases are medians of the core runs; with one run they add up to its total, which
  // is at most the core wall time (that also builds the search).
  EXPECT_LE(phases, number(cell("core s")) + 0.006);
  EXPECT_GE(number(cell("stages")), 1.0);
  EXPECT_GE(number(cell("iterations")), number(cell("stages")));
  const pcl::l1skeleton::Parameters defaults;
  const long expected_samples = std::min(
      2000L, std::max(std::lround(defaults.sample_ratio * 2000.0),
                      static_cast<long>(defaults.min_sample_count)));
  EXPECT_EQ(cell("samples"), std::to_string(expected_samples))
      << "max(5% of 2000, min_sample_count), at most the 2000 points";
  const double peak_mib = number(cell("peak MiB"));
  EXPECT_GT(peak_mib, 0.0);
  EXPECT_NEAR(number(cell("bytes/point")), peak_mib * 1024.0 * 1024.0 / 2000.0,
              halfUnit(cell("bytes/point")) + halfUnit(cell("peak MiB")) * 1024.0 * 1024.0 / 2000.0);
  EXPECT_GT(number(cell("core MiB")), 0.0);
  const double coverage = number(cell("coverage")), precision = number(cell("precision"));
  EXPECT_GE(coverage, 0.0);
  EXPECT_LE(coverage, 1.0);
  EXPECT_GE(precision, 0.0);
  EXPECT_LE(precision, 1.0);
  // A torus: one component and one loop in the truth.
  EXPECT_NE(cell("components").find("/1"), std::string::npos) << cell("components");
  EXPECT_NE(cell("loops").find("/1"), std::string::npos) << cell("loops");
  // ... and neither junctions nor ends.
  EXPECT_NE(cell("junctions").find("/0"), std::string::npos) << cell("junctions");
  EXPECT_NE(cell("ends").find("/0"), std::string::npos) << cell("ends");
  EXPECT_GE(number(cell("centring")), 0.0);
  EXPECT_GT(number(cell("length")), 0.0);
  EXPECT_TRUE(cell("pass") == "yes" || cell("pass") == "no") << cell("pass");
}

TEST(BenchTool, AKilledRunIsReportedAndLargerSizesSkipped)
{
  const ToolRun run =
      runTool("--sizes 2000,3000 --shapes y --repeat 1 --timeout 0.01 --no-data");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rows = rowsOf(run.out, "y");
  ASSERT_EQ(rows.size(), 2u) << run.out;
  EXPECT_EQ(rows[0][1], "2000");
  EXPECT_NE(rows[0][2].find("timed out after 0.01 s"), std::string::npos) << rows[0][2];
  EXPECT_NE(rows[0][2].find("MiB above the input"), std::string::npos) << rows[0][2];
  EXPECT_EQ(rows[1][1], "3000");
  EXPECT_NE(rows[1][2].find("skipped"), std::string::npos) << rows[1][2];
  EXPECT_EQ(rows[0].size(), kColumns.size());
}

/** The cells of the only torus row of a run, or a failure. */
std::vector<std::string>
onlyTorusRow(const ToolRun& run)
{
  EXPECT_EQ(run.status, 0) << run.err;
  const auto rows = rowsOf(run.out, "torus");
  EXPECT_EQ(rows.size(), 1u) << run.out;
  if (rows.size() != 1 || rows[0].size() != kColumns.size()) {
    ADD_FAILURE() << run.out;
    return std::vector<std::string>(kColumns.size());
  }
  return rows[0];
}

TEST(BenchTool, TheCommandLineToolCanBeLeftOut)
{
  const std::vector<std::string> r =
      onlyTorusRow(runTool("--sizes 2000 --shapes torus --repeat 1 --no-data --no-cli"));
  EXPECT_EQ(r[4], "–") << "cli s";
  EXPECT_GT(number(r[3]), 0.0) << "compute s";
}

TEST(BenchTool, ACommandLineToolThatWritesAnotherGraphIsNoted)
{
  // A stand-in for the tool that runs it with another mu: the graph it writes differs.
  const fs::path script = fs::path(PCL_L1SKELETON_TEST_TMP_DIR) / "bench_other_mu.sh";
  {
    std::ofstream out(script);
    out << "#!/bin/sh\nexec '" << PCL_L1SKELETON_TOOL_DIR << "pcl_l1_skeleton' \"$@\" --mu 0.2\n";
  }
  fs::permissions(script, fs::perms::owner_all);
  const ToolRun run =
      runTool("--sizes 2000 --shapes torus --repeat 1 --no-data --cli '" + script.string() + "'");
  const std::vector<std::string> r = onlyTorusRow(run);
  EXPECT_GT(number(r[4]), 0.0) << "cli s";
  EXPECT_NE(run.out.find("torus 2000: the command-line tool wrote another graph than compute"),
            std::string::npos)
      << run.out;
}

TEST(BenchTool, ACommandLineToolThatCannotStartFailsTheCase)
{
  const ToolRun run = runTool("--sizes 2000 --shapes torus --repeat 1 --no-data --cli '" +
                              std::string(PCL_L1SKELETON_TEST_TMP_DIR) + "/no_such_tool'");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rows = rowsOf(run.out, "torus");
  ASSERT_EQ(rows.size(), 1u) << run.out;
  EXPECT_NE(rows[0][2].find("cli exit status 127 (not started)"), std::string::npos) << rows[0][2];
  EXPECT_EQ(rows[0].size(), kColumns.size());
}

TEST(BenchTool, TheBudgetStopsTheRepeats)
{
  // The first repeat always runs; after it the case has used more than 1 ms.
  const ToolRun run = runTool("--sizes 2000 --shapes torus --repeat 5 --budget 0.001 --no-data");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rows = rowsOf(run.out, "torus");
  ASSERT_EQ(rows.size(), 1u) << run.out;
  ASSERT_EQ(rows[0].size(), kColumns.size()) << run.out;
  EXPECT_EQ(rows[0][2], "1");
}

TEST(BenchTool, AMissingDataFolderIsSkipped)
{
  const ToolRun run = runTool("--sizes 2000 --shapes y --repeat 1 --timeout 0.01 "
                              "--data '" + std::string(PCL_L1SKELETON_TEST_TMP_DIR) +
                              "/no_such_folder'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("Skipped: no folder"), std::string::npos) << run.out;
}

TEST(BenchTool, BadOptionsAreRefused)
{
  for (const char* arguments : {"--sizes 50", "--sizes 1000,x", "--shapes cube,blob",
                                "--repeat 0", "--timeout -1", "--timeout 0", "--budget -2", "--degradation dusty",
                                "--threads", "--frobnicate", "--cli", "--cli ''"}) {
    const ToolRun run = runTool(arguments);
    EXPECT_EQ(run.status, 2) << arguments;
    EXPECT_TRUE(run.out.empty()) << arguments;
    EXPECT_NE(run.err.find("pcl_l1_skeleton_bench: "), std::string::npos) << arguments;
  }
  const ToolRun help = runTool("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--sizes"), std::string::npos);
}

} // namespace
