/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * Helpers shared by the tests of the pcl_l1_skeleton tool: running the built binary,
 * test clouds, reading back its outputs.
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/io/skeleton_io.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace cli_test
{
namespace fs = std::filesystem;

/** A fresh, empty folder for one test, under the build's test folder. */
inline std::string
freshFolder(const std::string& name)
{
  const fs::path folder = fs::path(PCL_L1SKELETON_TEST_TMP_DIR) / ("cli_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder.string();
}

inline std::string
toolPath()
{
  return std::string(PCL_L1SKELETON_TOOL_DIR) + "pcl_l1_skeleton";
}

/** Single-quoted for the shell: any byte is safe inside, a quote is closed and escaped. */
inline std::string
shellQuote(const std::string& text)
{
  std::string quoted = "'";
  for (const char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

inline std::string
readBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void
writeBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(static_cast<bool>(out)) << path;
}

/** What one run of the tool gave. */
struct ToolRun
{
  int exit_code = -1;
  std::string out; //!< stdout
  std::string err; //!< stderr
};

/** Run the built tool with args; stdout and stderr are captured into files of folder named
 *  after tag, so that runs of one test do not mix. */
inline ToolRun
runTool(const std::vector<std::string>& args, const std::string& folder, const std::string& tag)
{
  const std::string out_path = folder + "/" + tag + ".stdout";
  const std::string err_path = folder + "/" + tag + ".stderr";
  std::string command = shellQuote(toolPath());
  for (const std::string& arg : args)
    command += " " + shellQuote(arg);
  command += " >" + shellQuote(out_path) + " 2>" + shellQuote(err_path) + " </dev/null";
  const int status = std::system(command.c_str());
  ToolRun run;
  run.exit_code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  run.out = readBytes(out_path);
  run.err = readBytes(err_path);
  return run;
}

/** The `key: value` lines of the summary. */
inline std::map<std::string, std::string>
summaryOf(const std::string& stdout_text)
{
  std::map<std::string, std::string> fields;
  std::istringstream in(stdout_text);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t colon = line.find(": ");
    if (colon != std::string::npos)
      fields[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return fields;
}

/** A summary field as a count; -1 when absent or not an integer. */
inline long long
summaryCount(const std::map<std::string, std::string>& fields, const std::string& key)
{
  const auto it = fields.find(key);
  if (it == fields.end() || it->second.empty())
    return -1;
  std::size_t used = 0;
  try {
    const long long value = std::stoll(it->second, &used);
    return used == it->second.size() ? value : -1;
  }
  catch (const std::exception&) {
    return -1;
  }
}

/** In [0, 1) from the raw 64-bit output, identical on every standard library. */
inline double
unit(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/** The centerline of a planar Y: three segments of length 1 from the origin, 120 degrees
 *  apart. */
inline std::vector<Eigen::Vector3d>
yArmEnds()
{
  std::vector<Eigen::Vector3d> ends;
  for (const double degrees : {90.0, 210.0, 330.0}) {
    const double a = degrees * M_PI / 180.0;
    ends.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  return ends;
}

constexpr double kYTubeRadius = 0.08;

/** Points on the surfaces of three tubes of radius kYTubeRadius around the Y's arms,
 *  points_per_arm each, uniform in length and angle. */
inline pcl::PointCloud<pcl::PointXYZ>
yScan(int points_per_arm, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const Eigen::Vector3d& end : yArmEnds()) {
    const Eigen::Vector3d d = end.normalized();
    const Eigen::Vector3d u = d.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d v = d.cross(u);
    for (int k = 0; k < points_per_arm; ++k) {
      const double s = unit(rng) * end.norm();
      const double theta = 2.0 * M_PI * unit(rng);
      const Eigen::Vector3d p =
          s * d + kYTubeRadius * (std::cos(theta) * u + std::sin(theta) * v);
      cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                    static_cast<float>(p.z())));
    }
  }
  return cloud;
}

/** Distance from p to the Y's centerline. */
inline double
distanceToY(const Eigen::Vector3d& p)
{
  double best = std::numeric_limits<double>::max();
  for (const Eigen::Vector3d& end : yArmEnds()) {
    const double t = std::clamp(p.dot(end) / end.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - t * end).norm());
  }
  return best;
}

/** Points on a torus of radii major (of the centerline circle, in the xy plane) and minor,
 *  uniform in both angles. */
inline pcl::PointCloud<pcl::PointXYZ>
torusScan(int points, double major, double minor, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int k = 0; k < points; ++k) {
    const double u = 2.0 * M_PI * unit(rng), v = 2.0 * M_PI * unit(rng);
    const double ring = major + minor * std::cos(v);
    cloud.push_back(pcl::PointXYZ(static_cast<float>(ring * std::cos(u)),
                                  static_cast<float>(ring * std::sin(u)),
                                  static_cast<float>(minor * std::sin(v))));
  }
  return cloud;
}

/** An ascii PLY written here, independently of the library's (binary) writer. */
inline std::string
asciiPly(const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  std::string text = "ply\nformat ascii 1.0\ncomment written by the cli test\nelement vertex " +
                     std::to_string(cloud.size()) +
                     "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  char line[128];
  for (const auto& p : cloud) {
    // 9 significant digits read back as the same float.
    std::snprintf(line, sizeof(line), "%.9g %.9g %.9g\n", p.x, p.y, p.z);
    text += line;
  }
  return text;
}

/** A skeleton read from an OBJ: `v x y z` and `l i j` (1-based) lines. */
struct ObjGraph
{
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::pair<long, long>> lines; //!< 0-based
  bool ok = true;                           //!< false on a line that is neither
};

inline ObjGraph
readObj(const std::string& path)
{
  ObjGraph graph;
  std::istringstream in(readBytes(path));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    if (!(words >> tag) || tag[0] == '#')
      continue;
    if (tag == "v") {
      Eigen::Vector3f v;
      if (!(words >> v.x() >> v.y() >> v.z()))
        graph.ok = false;
      graph.vertices.push_back(v);
    }
    else if (tag == "l") {
      long a = 0, b = 0;
      if (!(words >> a >> b))
        graph.ok = false;
      graph.lines.emplace_back(a - 1, b - 1);
    }
    else
      graph.ok = false;
  }
  return graph;
}

/** Connected components by breadth-first search, the reference for the tool's count. */
inline std::size_t
countComponents(std::size_t nodes, const std::vector<std::pair<long, long>>& edges)
{
  std::vector<std::vector<std::size_t>> adjacent(nodes);
  for (const auto& [a, b] : edges) {
    adjacent[static_cast<std::size_t>(a)].push_back(static_cast<std::size_t>(b));
    adjacent[static_cast<std::size_t>(b)].push_back(static_cast<std::size_t>(a));
  }
  std::vector<bool> seen(nodes, false);
  std::size_t components = 0;
  for (std::size_t start = 0; start < nodes; ++start) {
    if (seen[start])
      continue;
    ++components;
    std::vector<std::size_t> queue = {start};
    seen[start] = true;
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (const std::size_t next : adjacent[queue[q]])
        if (!seen[next]) {
          seen[next] = true;
          queue.push_back(next);
        }
  }
  return components;
}

/** Edges of a CurveSkeleton as index pairs. */
inline std::vector<std::pair<long, long>>
edgePairs(const pcl::CurveSkeleton& skeleton)
{
  std::vector<std::pair<long, long>> pairs;
  for (const pcl::Vertices& e : skeleton.edges)
    pairs.emplace_back(static_cast<long>(e.vertices[0]), static_cast<long>(e.vertices[1]));
  return pairs;
}

/** Read back a skeleton PLY written by the tool and check it against the summary the tool
 *  printed: a valid simple graph whose counts, recomputed here from the edges, are the
 *  summary's, and whose stored node types agree with the node degrees. */
inline void
expectPlyMatchesSummary(const std::string& ply_path,
                        const std::map<std::string, std::string>& summary,
                        pcl::CurveSkeleton& skeleton)
{
  std::string error;
  ASSERT_TRUE(pcl::l1skeleton::io::readSkeletonPLY(ply_path, skeleton, error)) << error;
  const std::size_t n = skeleton.nodes.size();
  std::set<std::pair<long, long>> unique_edges;
  std::vector<std::size_t> degree(n, 0);
  for (const auto& [a, b] : edgePairs(skeleton)) {
    ASSERT_TRUE(a >= 0 && b >= 0 && a != b && static_cast<std::size_t>(a) < n &&
                static_cast<std::size_t>(b) < n)
        << "edge " << a << "-" << b << " with " << n << " nodes";
    EXPECT_TRUE(unique_edges.insert(std::minmax(a, b)).second) << "edge " << a << "-" << b;
    ++degree[static_cast<std::size_t>(a)];
    ++degree[static_cast<std::size_t>(b)];
  }
  long long junctions = 0, ends = 0;
  for (std::size_t v = 0; v < n; ++v) {
    junctions += degree[v] >= 3 ? 1 : 0;
    ends += degree[v] == 1 ? 1 : 0;
    const pcl::SkeletonNodeType expected =
        degree[v] == 0   ? pcl::SkeletonNodeType::Isolated
        : degree[v] == 1 ? pcl::SkeletonNodeType::End
        : degree[v] == 2 ? pcl::SkeletonNodeType::Interior
                         : pcl::SkeletonNodeType::Junction;
    EXPECT_EQ(skeleton.node_type[v], expected) << "node " << v << " of degree " << degree[v];
  }
  const auto components =
      static_cast<long long>(countComponents(n, edgePairs(skeleton)));
  EXPECT_EQ(summaryCount(summary, "nodes"), static_cast<long long>(n));
  EXPECT_EQ(summaryCount(summary, "edges"), static_cast<long long>(skeleton.edges.size()));
  EXPECT_EQ(summaryCount(summary, "branches"), skeleton.num_branches);
  EXPECT_EQ(summaryCount(summary, "junctions"), junctions);
  EXPECT_EQ(summaryCount(summary, "ends"), ends);
  EXPECT_EQ(summaryCount(summary, "components"), components);
  EXPECT_EQ(summaryCount(summary, "loops"),
            static_cast<long long>(skeleton.edges.size()) - static_cast<long long>(n) + components);
}

} // namespace cli_test
