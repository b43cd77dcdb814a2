/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * pcl_l1_skeleton_report end to end on one small case: its row and summary agree with the
 * library run directly on the same scan and scored with evaluate(), its real-scan row with
 * the same skeleton's graph, and bad options or output folders give their exit statuses.
 */
#include <pcl_l1skeleton/evaluation/skeleton_metrics.h>
#include <pcl_l1skeleton/evaluation/truth_observability.h>
#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>
#include <pcl_l1skeleton/synthetic/degradation.h>
#include <pcl_l1skeleton/synthetic/scan.h>
#include <pcl_l1skeleton/synthetic/shapes.h>
#include <pcl_l1skeleton/synthetic/to_curve_skeleton.h>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
namespace evaluation = pcl::l1skeleton::evaluation;
namespace synthetic = pcl::l1skeleton::synthetic;

namespace
{
const std::string kTool = std::string(PCL_L1SKELETON_TOOL_DIR) + "pcl_l1_skeleton_report";
constexpr std::size_t kPoints = 3000;

std::string
freshFolder(const std::string& name)
{
  const fs::path folder = fs::path(PCL_L1SKELETON_TEST_TMP_DIR) / ("view_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder.string();
}

int
runTool(const std::string& arguments, const std::string& log)
{
  const std::string command = "'" + kTool + "' " + arguments + " >'" + log + "' 2>&1";
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::vector<std::string>
fileLines(const std::string& path)
{
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line))
    out.push_back(line);
  return out;
}

std::vector<std::string>
cells(const std::string& line)
{
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  std::getline(in, cell, '|');
  while (std::getline(in, cell, '|')) {
    const std::size_t first = cell.find_first_not_of(' ');
    const std::size_t last = cell.find_last_not_of(' ');
    out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!out.empty() && out.back().empty())
    out.pop_back();
  return out;
}

/** The one line that starts with prefix; fails the test unless there is exactly one. */
std::string
lineStartingWith(const std::vector<std::string>& lines, const std::string& prefix)
{
  std::vector<std::string> found;
  for (const std::string& line : lines)
    if (line.compare(0, prefix.size(), prefix) == 0)
      found.push_back(line);
  EXPECT_EQ(found.size(), 1u) << "lines starting with '" << prefix << "'";
  return found.empty() ? "" : found[0];
}

double
number(const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  EXPECT_EQ(end, text.c_str() + text.size()) << "not a number: '" << text << "'";
  return value;
}

/** The scan the tool makes for y/clean at scan seed 0, made here the same way, as floats. */
pcl::PointCloud<pcl::PointXYZ>::Ptr
yCleanScan(const synthetic::Centerline& centerline)
{
  synthetic::Degradation clean;
  EXPECT_TRUE(synthetic::degradationPreset("clean", clean));
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const Eigen::Vector3d& p : synthetic::makeScan(centerline, kPoints, clean, 0))
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
  return cloud;
}

std::string
gotOfTrue(int got, int truth)
{
  return std::to_string(got) + "/" + std::to_string(truth);
}
} // namespace

TEST(ReportTool, OneCaseAgreesWithTheLibrary)
{
  const std::string folder = freshFolder("report_one_case");
  const std::string out = folder + "/out", data = folder + "/data", log = folder + "/log.txt";

  // The scan the tool makes for y/clean (seed 0), computed here the same way.
  const synthetic::Centerline centerline = synthetic::makeShape(synthetic::Shape::Y, 0);
  const auto cloud = yCleanScan(centerline);
  ASSERT_EQ(cloud->size(), kPoints);
  // The same points as a real scan: a binary PLY of floats reads back bit for bit, so both
  // sections of the report must describe the same skeleton.
  fs::create_directories(data);
  std::string error;
  ASSERT_TRUE(pcl::l1skeleton::io::writePointCloud(data + "/y.ply", *cloud, error)) << error;
  std::ofstream(data + "/README.md") << "not a point cloud\n";

  pcl::L1MedialSkeleton<pcl::PointXYZ> method;
  method.setInputCloud(cloud);
  pcl::CurveSkeleton skeleton;
  ASSERT_TRUE(method.compute(skeleton));
  const evaluation::SkeletonMetrics m = evaluation::evaluate(
      skeleton, synthetic::toCurveSkeleton(centerline), evaluation::MetricsOptions());
  std::string why;
  const bool pass = evaluation::passes(m, &why);

  ASSERT_EQ(runTool("--shapes y --degradations clean --points 3000 --no-pictures --out '" + out +
                        "' --data '" + data + "' --commit abc1234",
                    log),
            0)
      << fileLines(log).size() << " lines of output in " << log;
  const std::vector<std::string> report = fileLines(out + "/report.md");
  ASSERT_FALSE(report.empty());

  const std::vector<std::string> row = cells(lineStartingWith(report, "| y | clean |"));
  ASSERT_EQ(row.size(), 15u);
  EXPECT_EQ(row[2], pass ? "pass" : "FAIL") << why;
  EXPECT_NEAR(number(row[3]), m.coverage, 5e-4 + 1e-9);
  EXPECT_NEAR(number(row[4]), evaluation::unseenFraction(synthetic::toCurveSkeleton(centerline), *cloud),
              5e-4 + 1e-9);
  EXPECT_NEAR(number(row[5]), m.precision, 5e-4 + 1e-9);
  EXPECT_NEAR(number(row[6]), m.centring_median, 5e-4 + 1e-9);
  EXPECT_NEAR(number(row[7]), m.centring_p95, 5e-4 + 1e-9);
  EXPECT_EQ(row[8], gotOfTrue(m.components, m.truth_components));
  EXPECT_EQ(row[9], gotOfTrue(m.loops, m.truth_loops));
  EXPECT_EQ(row[10], gotOfTrue(m.junctions, m.truth_junctions));
  EXPECT_EQ(row[11], gotOfTrue(m.ends, m.truth_ends));
  EXPECT_GT(number(row[12]), 0.0); // time s
  EXPECT_GT(number(row[13]), 1.0); // peak MiB: at least the program itself
  EXPECT_EQ(row[14], "-");         // --no-pictures

  // The summary of a single case is that case.
  const std::string summary = lineStartingWith(report, "Passed ");
  char centring[32];
  std::snprintf(centring, sizeof(centring), "%.3f", m.centring_median);
  EXPECT_EQ(summary, std::string("Passed ") + (pass ? "1" : "0") + " of 1; clean+noise passed " +
                         (pass ? "1" : "0") + " of 1; median centring error " + centring + ".");
  if (!pass) {
    EXPECT_NE(lineStartingWith(report, "- y / clean: ").find(why), std::string::npos);
  }

  // The real-scan section: the README is not a cloud, y.ply is the same skeleton.
  std::set<std::string> edges;
  for (const pcl::Vertices& e : skeleton.edges)
    edges.insert(std::to_string(std::min(e.vertices[0], e.vertices[1])) + "-" +
                 std::to_string(std::max(e.vertices[0], e.vertices[1])));
  std::vector<int> degree(skeleton.nodes.size(), 0);
  for (const pcl::Vertices& e : skeleton.edges) {
    ++degree[e.vertices[0]];
    ++degree[e.vertices[1]];
  }
  int junctions = 0, ends = 0;
  for (const int d : degree) {
    junctions += d >= 3;
    ends += d == 1;
  }
  const std::vector<std::string> scan = cells(lineStartingWith(report, "| y.ply |"));
  ASSERT_EQ(scan.size(), 12u);
  EXPECT_EQ(scan[1], std::to_string(kPoints));
  EXPECT_EQ(scan[2], std::to_string(skeleton.nodes.size()));
  EXPECT_EQ(scan[3], std::to_string(edges.size()));
  EXPECT_EQ(scan[4], std::to_string(skeleton.num_branches));
  EXPECT_EQ(scan[5], std::to_string(junctions));
  EXPECT_EQ(scan[6], std::to_string(ends));
  // E - V + C with C from the synthetic row, which scored this same graph.
  EXPECT_EQ(scan[8], std::to_string(m.components));
  EXPECT_EQ(scan[7], std::to_string(static_cast<int>(edges.size()) -
                                    static_cast<int>(skeleton.nodes.size()) + m.components));
  for (const std::string& line : report)
    EXPECT_EQ(line.find("README"), std::string::npos) << line;

  EXPECT_FALSE(lineStartingWith(report, "- Command: `").empty());
  EXPECT_EQ(lineStartingWith(report, "- Commit: "), "- Commit: abc1234");
  EXPECT_FALSE(lineStartingWith(report, "- Date: ").empty());
  EXPECT_FALSE(fs::exists(out + "/pictures"));
}

TEST(ReportTool, AMethodSeedDrawsOtherSamplesOfTheSameScans)
{
  // The same scan (y/clean, seed 0) skeletonized here with the method's seed 2: the report
  // with --method-seed 2 scores that skeleton, and says which seed it used.
  const std::string folder = freshFolder("report_method_seed");
  const std::string log = folder + "/log.txt";
  const synthetic::Centerline centerline = synthetic::makeShape(synthetic::Shape::Y, 0);
  const auto cloud = yCleanScan(centerline);
  const auto metrics_with_seed = [&](std::uint64_t seed) {
    pcl::L1MedialSkeleton<pcl::PointXYZ> method;
    method.setInputCloud(cloud);
    method.setSeed(seed);
    pcl::CurveSkeleton skeleton;
    EXPECT_TRUE(method.compute(skeleton));
    return evaluation::evaluate(skeleton, synthetic::toCurveSkeleton(centerline),
                                evaluation::MetricsOptions());
  };
  const auto report_row = [&](const std::string& extra, const std::string& name) {
    const std::string out = folder + "/" + name;
    EXPECT_EQ(runTool("--shapes y --degradations clean --points 3000 --no-pictures --data '" +
                          folder + "/none' --out '" + out + "' " + extra,
                      log),
              0);
    return fileLines(out + "/report.md");
  };
  const evaluation::SkeletonMetrics seed2 = metrics_with_seed(2), seed0 = metrics_with_seed(0);
  // The check below needs two draws that score differently.
  ASSERT_GT(std::abs(seed2.centring_median - seed0.centring_median), 2e-3);

  const std::vector<std::string> with2 = report_row("--method-seed 2", "seed2");
  const std::vector<std::string> row = cells(lineStartingWith(with2, "| y | clean |"));
  ASSERT_EQ(row.size(), 15u);
  EXPECT_NEAR(number(row[3]), seed2.coverage, 5e-4 + 1e-9);
  EXPECT_NEAR(number(row[5]), seed2.precision, 5e-4 + 1e-9);
  EXPECT_NEAR(number(row[6]), seed2.centring_median, 5e-4 + 1e-9);
  EXPECT_NE(lineStartingWith(with2, "3000 points per scan, seed 0, method seed 2,"), "");

  // Without the option the library's default draw, and no mention of a method seed.
  const std::vector<std::string> plain = report_row("", "plain");
  const std::vector<std::string> plain_row = cells(lineStartingWith(plain, "| y | clean |"));
  ASSERT_EQ(plain_row.size(), 15u);
  EXPECT_NEAR(number(plain_row[6]), seed0.centring_median, 5e-4 + 1e-9);
  EXPECT_NE(lineStartingWith(plain, "3000 points per scan, seed 0, the library's defaults"), "");
}

TEST(ReportTool, BadOptionsAndOutputFolders)
{
  const std::string folder = freshFolder("report_options");
  const std::string log = folder + "/log.txt";
  for (const std::string options :
       {"--shapes bogus", "--shapes y,", "--degradations fog", "--points 5", "--points x",
        "--seed -1", "--method-seed -1", "--method-seed x", "--bogus", "--out", "extra"})
    // The option under test comes last, so that "--out" lacks its value.
    EXPECT_EQ(runTool("--no-pictures --out '" + folder + "/never' " + options, log), 2) << options;
  EXPECT_FALSE(fs::exists(folder + "/never"));

  // A file where the output folder should be: it cannot be made.
  std::ofstream(folder + "/file") << "x";
  EXPECT_EQ(runTool("--no-pictures --out '" + folder + "/file/out'", log), 1);
  EXPECT_NE(fileLines(log).at(0).find(folder + "/file/out"), std::string::npos);
}
