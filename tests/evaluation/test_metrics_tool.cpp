/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * pcl_l1_skeleton_metrics end to end: PLY files written with writeSkeleton, its output parsed
 * back and compared with evaluate() on the same files, and its exit statuses.
 */
#include <pcl_l1skeleton/evaluation/skeleton_metrics.h>
#include <pcl_l1skeleton/evaluation/truth_observability.h>
#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/skeleton_io.h>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using pcl::CurveSkeleton;
namespace evaluation = pcl::l1skeleton::evaluation;

namespace
{
const std::string kTool = std::string(PCL_L1SKELETON_TOOL_DIR) + "pcl_l1_skeleton_metrics";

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

/** Runs the tool with the given arguments (already quoted as needed). */
ToolRun
runTool(const std::string& folder, const std::string& arguments)
{
  const std::string out = folder + "/stdout.txt", err = folder + "/stderr.txt";
  const std::string command = "'" + kTool + "' " + arguments + " >'" + out + "' 2>'" + err + "'";
  ToolRun run;
  const int raw = std::system(command.c_str());
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.out = readText(out);
  run.err = readText(err);
  return run;
}

std::string
freshFolder(const std::string& name)
{
  const fs::path folder = fs::path(PCL_L1SKELETON_TEST_TMP_DIR) / ("evaluation_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder.string();
}

CurveSkeleton
graph(const std::vector<std::array<float, 3>>& points,
      const std::vector<std::pair<int, int>>& edges,
      const std::vector<float>& radii)
{
  CurveSkeleton g;
  for (const auto& p : points)
    g.nodes.push_back(pcl::PointXYZ(p[0], p[1], p[2]));
  for (const auto& [a, b] : edges) {
    pcl::Vertices e;
    e.vertices = {a, b};
    g.edges.push_back(e);
  }
  g.node_radius = radii;
  return g;
}

/** A Y-shaped truth with a loop on one arm, and a skeleton that is close but not equal to
 *  it: the scores are all non-trivial. */
void
writeFiles(const std::string& folder, std::string& skeleton_path, std::string& truth_path)
{
  const CurveSkeleton truth = graph(
      {{0, 0, 0}, {5, 0, 0}, {9, 3, 0}, {9, -3, 0}, {12, -3, 0}, {12, -6, 0}, {9, -6, 0}},
      {{0, 1}, {1, 2}, {1, 3}, {3, 4}, {4, 5}, {5, 6}, {6, 3}},
      {0.8f, 1.0f, 0.6f, 0.7f, 0.7f, 0.7f, 0.7f});
  const CurveSkeleton skeleton = graph(
      {{-1, 0.3f, 0}, {5.2f, 0.1f, 0}, {9.5f, 3.2f, 0}, {9, -2.8f, 0.2f}, {12.3f, -3, 0},
       {12, -6.4f, 0}, {5.1f, 0.9f, 0}},
      {{0, 1}, {1, 2}, {1, 3}, {3, 4}, {4, 5}, {6, 1}},
      {});
  skeleton_path = folder + "/skeleton.ply";
  truth_path = folder + "/truth.ply";
  std::string error;
  ASSERT_TRUE(pcl::l1skeleton::io::writeSkeleton(skeleton_path, skeleton, error)) << error;
  ASSERT_TRUE(pcl::l1skeleton::io::writeSkeleton(truth_path, truth, error)) << error;
}

/** evaluate() on the files as the tool reads them. */
evaluation::SkeletonMetrics
expectedMetrics(const std::string& skeleton_path,
                const std::string& truth_path,
                const evaluation::MetricsOptions& options)
{
  CurveSkeleton skeleton, truth;
  std::string error;
  EXPECT_TRUE(pcl::l1skeleton::io::readSkeletonPLY(skeleton_path, skeleton, error)) << error;
  EXPECT_TRUE(pcl::l1skeleton::io::readSkeletonPLY(truth_path, truth, error)) << error;
  return evaluation::evaluate(skeleton, truth, options);
}

void
expectSameValues(const evaluation::SkeletonMetrics& m, std::map<std::string, std::string> values)
{
  const auto real = [&](const std::string& key, double expected) {
    ASSERT_EQ(values.count(key), 1u) << key;
    EXPECT_EQ(std::strtod(values[key].c_str(), nullptr), expected) << key << ": " << values[key];
    values.erase(key);
  };
  const auto integer = [&](const std::string& key, int expected) {
    ASSERT_EQ(values.count(key), 1u) << key;
    EXPECT_EQ(values[key], std::to_string(expected)) << key;
    values.erase(key);
  };
  real("coverage", m.coverage);
  real("precision", m.precision);
  real("centring_median", m.centring_median);
  real("centring_p95", m.centring_p95);
  integer("components", m.components);
  integer("loops", m.loops);
  integer("junctions", m.junctions);
  integer("ends", m.ends);
  integer("truth_components", m.truth_components);
  integer("truth_loops", m.truth_loops);
  integer("truth_junctions", m.truth_junctions);
  integer("truth_ends", m.truth_ends);
  real("skeleton_length", m.skeleton_length);
  real("truth_length", m.truth_length);
  std::string why;
  const bool pass = evaluation::passes(m, &why);
  ASSERT_EQ(values.count("pass"), 1u);
  EXPECT_EQ(values["pass"], pass ? "true" : "false");
  values.erase("pass");
  if (!pass) {
    ASSERT_EQ(values.count("reason"), 1u);
    EXPECT_EQ(values["reason"], why);
  }
  values.erase("reason");
  for (const auto& [key, value] : values)
    ADD_FAILURE() << "unexpected key " << key << ": " << value;
}

std::map<std::string, std::string>
parseLines(const std::string& text)
{
  std::map<std::string, std::string> values;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t colon = line.find(": ");
    EXPECT_NE(colon, std::string::npos) << line;
    if (colon != std::string::npos)
      values[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return values;
}

/** The flat JSON object the tool prints: "key": value members, values being numbers,
 *  null, booleans or strings without escapes (as the tool's are). */
std::map<std::string, std::string>
parseJson(const std::string& text)
{
  std::map<std::string, std::string> values;
  std::size_t i = text.find('{');
  while (i != std::string::npos && i < text.size()) {
    const std::size_t key_start = text.find('"', i);
    if (key_start == std::string::npos)
      break;
    const std::size_t key_end = text.find('"', key_start + 1);
    const std::size_t colon = text.find(": ", key_end);
    if (key_end == std::string::npos || colon != key_end + 1) {
      ADD_FAILURE() << "malformed JSON: " << text;
      break;
    }
    const std::string key = text.substr(key_start + 1, key_end - key_start - 1);
    std::size_t value_start = colon + 2, value_end;
    if (text[value_start] == '"') {
      value_end = text.find('"', ++value_start);
      i = value_end + 1;
    }
    else {
      value_end = text.find_first_of(",}", value_start);
      i = value_end;
    }
    if (value_end == std::string::npos) {
      ADD_FAILURE() << "malformed JSON: " << text;
      break;
    }
    values[key] = text.substr(value_start, value_end - value_start);
  }
  return values;
}
} // namespace

class MetricsTool : public ::testing::Test
{
protected:
  void
  SetUp() override
  {
    if (!fs::exists(kTool))
      GTEST_SKIP() << kTool << " was not built (PCL_L1SKELETON_BUILD_TOOLS=OFF?)";
  }
};

TEST_F(MetricsTool, KeyValueLinesMatchEvaluate)
{
  const std::string folder = freshFolder("lines");
  std::string skeleton, truth;
  writeFiles(folder, skeleton, truth);
  const ToolRun run = runTool(folder, "'" + skeleton + "' '" + truth + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const evaluation::SkeletonMetrics m = expectedMetrics(skeleton, truth, {});
  // The graphs differ in loops and length, so every field is tested on a real value.
  EXPECT_EQ(m.truth_loops, 1);
  EXPECT_EQ(m.loops, 0);
  EXPECT_GT(m.coverage, 0.0);
  EXPECT_LT(m.coverage, 1.0);
  expectSameValues(m, parseLines(run.out));
}

TEST_F(MetricsTool, JsonAndToleranceFactor)
{
  const std::string folder = freshFolder("json");
  std::string skeleton, truth;
  writeFiles(folder, skeleton, truth);
  const ToolRun run = runTool(folder, "'" + skeleton + "' '" + truth + "' --json --tolerance-factor 2.5");
  ASSERT_EQ(run.status, 0) << run.err;
  // One line holding one object.
  ASSERT_FALSE(run.out.empty());
  EXPECT_EQ(run.out.find('\n'), run.out.size() - 1);
  EXPECT_EQ(run.out.front(), '{');
  EXPECT_EQ(run.out[run.out.size() - 2], '}');
  evaluation::MetricsOptions options;
  options.tolerance_factor = 2.5;
  const evaluation::SkeletonMetrics m = expectedMetrics(skeleton, truth, options);
  EXPECT_GT(m.coverage, expectedMetrics(skeleton, truth, {}).coverage);
  expectSameValues(m, parseJson(run.out));
}

TEST_F(MetricsTool, CloudAddsTheUnseenFraction)
{
  const std::string folder = freshFolder("cloud");
  std::string skeleton, truth;
  writeFiles(folder, skeleton, truth);
  // Points round the truth's first edge only, (0,0,0)-(5,0,0) of radius 0.8 to 1: the
  // rest of the centerline is unseen.
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i <= 500; ++i)
    for (int k = 0; k < 8; ++k) {
      const double phi = 2.0 * 3.14159265358979323846 * k / 8.0;
      const auto x = static_cast<float>(0.01 * i), y = static_cast<float>(0.9 * std::cos(phi)),
                 z = static_cast<float>(0.9 * std::sin(phi));
      cloud.push_back(pcl::PointXYZ(x, y, z));
    }
  const std::string cloud_path = folder + "/scan.pcd";
  std::string error;
  ASSERT_TRUE(pcl::l1skeleton::io::writePointCloud(cloud_path, cloud, error)) << error;
  const std::string files = "'" + skeleton + "' '" + truth + "'";
  const ToolRun run = runTool(folder, files + " --cloud '" + cloud_path + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto values = parseLines(run.out);
  ASSERT_EQ(values.count("unseen"), 1u) << run.out;
  CurveSkeleton t;
  pcl::PointCloud<pcl::PointXYZ> read_back;
  ASSERT_TRUE(pcl::l1skeleton::io::readSkeletonPLY(truth, t, error)) << error;
  ASSERT_TRUE(pcl::l1skeleton::io::readPointCloud(cloud_path, read_back, error)) << error;
  const double expected = evaluation::unseenFraction(t, read_back);
  EXPECT_GT(expected, 0.5); // 5 of the truth's length 27 is scanned
  EXPECT_LT(expected, 0.9);
  EXPECT_DOUBLE_EQ(std::strtod(values.at("unseen").c_str(), nullptr), expected);
  // Without --cloud there is no such line; with an unreadable cloud the tool exits 1.
  EXPECT_EQ(parseLines(runTool(folder, files).out).count("unseen"), 0u);
  const ToolRun bad = runTool(folder, files + " --cloud '" + folder + "/none.pcd'");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("cloud"), std::string::npos) << bad.err;
  EXPECT_EQ(runTool(folder, files + " --cloud").status, 2);
}

TEST_F(MetricsTool, UnreadableFilesExitOne)
{
  const std::string folder = freshFolder("unreadable");
  std::string skeleton, truth;
  writeFiles(folder, skeleton, truth);
  const std::string missing = folder + "/missing.ply";
  ToolRun run = runTool(folder, "'" + skeleton + "' '" + missing + "'");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("missing.ply"), std::string::npos) << run.err;
  EXPECT_TRUE(run.out.empty());

  const std::string garbage = folder + "/garbage.ply";
  std::ofstream(garbage) << "not a ply file\n";
  run = runTool(folder, "'" + garbage + "' '" + truth + "'");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("skeleton"), std::string::npos) << run.err;
}

TEST_F(MetricsTool, BadOptionsExitTwo)
{
  const std::string folder = freshFolder("options");
  std::string skeleton, truth;
  writeFiles(folder, skeleton, truth);
  const std::string files = "'" + skeleton + "' '" + truth + "'";
  for (const std::string& arguments :
       {files + " --tolerance-factor", files + " --tolerance-factor abc",
        files + " --tolerance-factor -1", files + " --tolerance-factor nan",
        files + " --sample-spacing-ratio 0", files + " --frobnicate", "'" + skeleton + "'",
        files + " extra.ply"}) {
    const ToolRun run = runTool(folder, arguments);
    EXPECT_EQ(run.status, 2) << arguments;
    EXPECT_FALSE(run.err.empty()) << arguments;
    EXPECT_TRUE(run.out.empty()) << arguments;
  }
  const ToolRun help = runTool(folder, "--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("Usage"), std::string::npos);
}
