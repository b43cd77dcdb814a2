/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * pcl_l1_skeleton_synth: a synthetic raw scan of a tube-like shape with a known centerline,
 * optionally with that centerline as a skeleton graph (the ground truth).
 */
#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/skeleton_io.h>
#include <pcl_l1skeleton/io/text_utils.h>
#include <pcl_l1skeleton/synthetic/degradation.h>
#include <pcl_l1skeleton/synthetic/scan.h>
#include <pcl_l1skeleton/synthetic/shapes.h>
#include <pcl_l1skeleton/synthetic/to_curve_skeleton.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace synthetic = pcl::l1skeleton::synthetic;

namespace
{
std::string
joined(const std::vector<std::string>& names)
{
  std::string s;
  for (const std::string& name : names)
    s += (s.empty() ? "" : "|") + name;
  return s;
}

std::vector<std::string>
shapeNames()
{
  std::vector<std::string> names;
  for (const synthetic::Shape shape : synthetic::allShapes())
    names.push_back(synthetic::shapeName(shape));
  return names;
}

void
printUsage(std::ostream& out)
{
  out << "Usage: pcl_l1_skeleton_synth SHAPE OUTPUT_CLOUD [options]\n"
         "\n"
         "Write a synthetic raw scan of a tube-like shape whose centerline and radii are known.\n"
         "\n"
         "  SHAPE          "
      << joined(shapeNames())
      << "\n"
         "  OUTPUT_CLOUD   .pcd, .ply, .xyz, .txt or .csv\n"
         "\n"
         "Options:\n"
         "  --points N       number of points (default 20000)\n"
         "  --degrade NAME   preset: "
      << joined(synthetic::degradationPresetNames())
      << " (default clean);\n"
         "                   the options below override its fields\n"
         "  --noise F        Gaussian noise sigma, fraction of the bounding-box diagonal\n"
         "  --outliers F     fraction of outliers, uniform in the box enlarged by 10%\n"
         "  --views K        keep only what K viewpoints see (0 = whole surface, max "
      << synthetic::kMaxViews
      << ")\n"
         "  --nonuniform F   density variation strength in [0, 1] (20x at 1)\n"
         "  --seed S         random seed (default 0); also draws the tree\n"
         "  --truth PATH     write the true centerline as a skeleton graph (.ply, .obj, .pcd)\n"
         "  --help           show this help\n";
}

/** \brief Parse all of text as a finite double. */
bool
parseDouble(const std::string& text, double& value)
{
  if (text.empty())
    return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
}

int
fail(const std::string& message)
{
  std::cerr << "pcl_l1_skeleton_synth: " << message << "\n"
            << "Run pcl_l1_skeleton_synth --help for the usage.\n";
  return EXIT_FAILURE;
}
} // namespace

int
main(int argc, char** argv)
{
  std::vector<std::string> positional;
  std::uint64_t num_points = 20000, seed = 0;
  std::string preset = "clean", truth_path;
  // Overrides of the preset, applied after it whatever the order of the options.
  bool has_noise = false, has_outliers = false, has_views = false, has_nonuniform = false;
  double noise = 0.0, outliers = 0.0, nonuniform = 0.0;
  std::uint64_t views = 0;

  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      printUsage(std::cout);
      return EXIT_SUCCESS;
    }
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      if (i + 1 >= argc)
        return fail("option " + arg + " needs a value");
      const std::string value = argv[++i];
      bool ok = true;
      std::string expected = "a number";
      if (arg == "--points" || arg == "--views" || arg == "--seed")
        expected = arg == "--points" ? "a positive integer" : "a non-negative integer";
      if (arg == "--points")
        ok = pcl::l1skeleton::io::parseUnsigned(value, num_points) && num_points > 0;
      else if (arg == "--degrade")
        preset = value;
      else if (arg == "--noise")
        ok = has_noise = parseDouble(value, noise);
      else if (arg == "--outliers")
        ok = has_outliers = parseDouble(value, outliers);
      else if (arg == "--views")
        ok = has_views = pcl::l1skeleton::io::parseUnsigned(value, views);
      else if (arg == "--nonuniform")
        ok = has_nonuniform = parseDouble(value, nonuniform);
      else if (arg == "--seed")
        ok = pcl::l1skeleton::io::parseUnsigned(value, seed);
      else if (arg == "--truth") {
        truth_path = value;
        ok = !value.empty();
        expected = "a path";
      }
      else
        return fail("unknown option " + arg);
      if (!ok)
        return fail("invalid value '" + value + "' for " + arg + " (expected " + expected + ")");
      continue;
    }
    positional.push_back(arg);
  }
  if (positional.size() != 2)
    return fail("expected SHAPE and OUTPUT_CLOUD, got " + std::to_string(positional.size()) +
                " positional argument(s)");

  synthetic::Shape shape;
  if (!synthetic::shapeFromName(positional[0], shape))
    return fail("unknown shape '" + positional[0] + "' (expected one of " +
                joined(shapeNames()) + ")");
  synthetic::Degradation degradation;
  if (!synthetic::degradationPreset(preset, degradation))
    return fail("unknown --degrade preset '" + preset + "' (expected one of " +
                joined(synthetic::degradationPresetNames()) + ")");
  if (has_noise)
    degradation.noise = noise;
  if (has_outliers)
    degradation.outliers = outliers;
  if (has_views)
    degradation.views = views > static_cast<std::uint64_t>(synthetic::kMaxViews)
                            ? synthetic::kMaxViews + 1 // rejected just below, with its range
                            : static_cast<int>(views);
  if (has_nonuniform)
    degradation.nonuniform = nonuniform;
  std::string error;
  if (!synthetic::checkDegradation(degradation, error))
    return fail(error);
  if (num_points > 100000000ULL)
    return fail("--points " + std::to_string(num_points) + " is more than 100000000");

  const synthetic::Centerline centerline = synthetic::makeShape(shape, seed);
  const pcl::l1skeleton::Points points =
      synthetic::makeScan(centerline, static_cast<std::size_t>(num_points), degradation, seed);
  if (points.size() != num_points)
    return fail("could not make the scan of " + positional[0]);

  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(points.size());
  for (const Eigen::Vector3d& p : points)
    cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()),
                                  static_cast<float>(p.y()),
                                  static_cast<float>(p.z())));
  if (!pcl::l1skeleton::io::writePointCloud(positional[1], cloud, error))
    return fail(error);
  if (!truth_path.empty() &&
      !pcl::l1skeleton::io::writeSkeleton(truth_path, synthetic::toCurveSkeleton(centerline), error))
    return fail(error);

  std::cout << "pcl_l1_skeleton_synth: wrote " << points.size() << " points of " << positional[0]
            << " to " << positional[1];
  if (!truth_path.empty())
    std::cout << " and its centerline (" << centerline.nodes.size() << " nodes, "
              << centerline.edges.size() << " edges) to " << truth_path;
  std::cout << "\n";
  return EXIT_SUCCESS;
}
