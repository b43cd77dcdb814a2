/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * pcl_l1_skeleton_metrics: scores of a skeleton graph against its ground-truth centerline.
 */
#include <pcl_l1skeleton/evaluation/skeleton_metrics.h>
#include <pcl_l1skeleton/evaluation/truth_observability.h>
#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/skeleton_io.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace evaluation = pcl::l1skeleton::evaluation;

namespace
{
constexpr int kExitBadFile = 1;
constexpr int kExitBadOption = 2;

void
printUsage(std::ostream& out)
{
  out << "Usage: pcl_l1_skeleton_metrics SKELETON.ply TRUTH.ply [options]\n"
         "\n"
         "Score a skeleton graph against the true centerline graph, whose node radii are the\n"
         "tube radius: coverage and precision (fractions of length within tolerance),\n"
         "centring (distance to the centerline over the radius), and graph counts.\n"
         "\n"
         "Options:\n"
         "  --tolerance-factor F      tolerance = F times the local truth radius (default 1)\n"
         "  --sample-spacing-ratio R  edge sampling, R times the median truth radius\n"
         "                            (default 0.25)\n"
         "  --cloud FILE              the scan the skeleton was made from (.pcd, .ply, .xyz,\n"
         "                            .txt, .csv): also print unseen, the fraction of the true\n"
         "                            centerline with fewer than 3 scan points within 1.5\n"
         "                            local radii, which no skeleton from the data can cover\n"
         "  --json                    one JSON object on one line instead of key: value lines\n"
         "  --help                    show this help\n"
         "\n"
         "Exit status: 0 when scored (whether it passes or not), 1 for a file that cannot be\n"
         "read, 2 for bad options.\n";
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
fail(int status, const std::string& message)
{
  std::cerr << "pcl_l1_skeleton_metrics: " << message << "\n";
  if (status == kExitBadOption)
    std::cerr << "Run pcl_l1_skeleton_metrics --help for the usage.\n";
  return status;
}

/** \brief All the digits a double needs to read back the same; nan/inf spelled so. */
std::string
formatDouble(double value)
{
  char text[40];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

std::string
jsonString(const std::string& text)
{
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\')
      quoted += std::string("\\") + c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof(escape), "\\u%04x", static_cast<unsigned>(c));
      quoted += escape;
    }
    else
      quoted += c;
  }
  return quoted + "\"";
}

/** \brief One output field: its name and its number as text. */
struct Field
{
  std::string key, value;
};

std::vector<Field>
fieldsOf(const evaluation::SkeletonMetrics& m)
{
  const auto real = [](const char* key, double v) { return Field{key, formatDouble(v)}; };
  const auto integer = [](const char* key, int v) {
    return Field{key, std::to_string(v)};
  };
  return {real("coverage", m.coverage),
          real("precision", m.precision),
          real("centring_median", m.centring_median),
          real("centring_p95", m.centring_p95),
          integer("components", m.components),
          integer("loops", m.loops),
          integer("junctions", m.junctions),
          integer("ends", m.ends),
          integer("truth_components", m.truth_components),
          integer("truth_loops", m.truth_loops),
          integer("truth_junctions", m.truth_junctions),
          integer("truth_ends", m.truth_ends),
          real("skeleton_length", m.skeleton_length),
          real("truth_length", m.truth_length)};
}
} // namespace

int
main(int argc, char** argv)
{
  std::vector<std::string> positional;
  evaluation::MetricsOptions options;
  bool json = false;
  std::string cloud_path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      printUsage(std::cout);
      return EXIT_SUCCESS;
    }
    if (arg == "--json") {
      json = true;
      continue;
    }
    if (arg == "--cloud") {
      if (i + 1 >= argc)
        return fail(kExitBadOption, "option --cloud needs a file");
      cloud_path = argv[++i];
      continue;
    }
    if (arg == "--tolerance-factor" || arg == "--sample-spacing-ratio") {
      if (i + 1 >= argc)
        return fail(kExitBadOption, "option " + arg + " needs a value");
      const std::string value = argv[++i];
      double& target =
          arg == "--tolerance-factor" ? options.tolerance_factor : options.sample_spacing_ratio;
      if (!parseDouble(value, target))
        return fail(kExitBadOption, "invalid value '" + value + "' for " + arg +
                                        " (expected a number)");
      continue;
    }
    if (arg.size() > 1 && arg[0] == '-')
      return fail(kExitBadOption, "unknown option " + arg);
    positional.push_back(arg);
  }
  if (positional.size() != 2)
    return fail(kExitBadOption, "expected SKELETON.ply and TRUTH.ply, got " +
                                    std::to_string(positional.size()) +
                                    " positional argument(s)");
  std::string error;
  if (!evaluation::validOptions(options, &error))
    return fail(kExitBadOption, error);

  pcl::CurveSkeleton skeleton, truth;
  if (!pcl::l1skeleton::io::readSkeletonPLY(positional[0], skeleton, error))
    return fail(kExitBadFile, "cannot read the skeleton: " + error);
  if (!pcl::l1skeleton::io::readSkeletonPLY(positional[1], truth, error))
    return fail(kExitBadFile, "cannot read the truth: " + error);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  if (!cloud_path.empty() && !pcl::l1skeleton::io::readPointCloud(cloud_path, cloud, error))
    return fail(kExitBadFile, "cannot read the cloud: " + error);
  bool has_radius = false;
  for (const float r : truth.node_radius)
    has_radius = has_radius || (std::isfinite(r) && r > 0.0f);
  if (!has_radius)
    std::cerr << "pcl_l1_skeleton_metrics: warning: " << positional[1]
              << " has no positive node radius, so the tolerance is 0\n";

  const evaluation::SkeletonMetrics metrics = evaluation::evaluate(skeleton, truth, options);
  std::string reason;
  const bool pass = evaluation::passes(metrics, &reason);

  std::vector<Field> fields = fieldsOf(metrics);
  if (!cloud_path.empty())
    fields.push_back({"unseen", formatDouble(evaluation::unseenFraction(truth, cloud))});
  if (json) {
    // JSON has no NaN or infinity: such values are null.
    std::string line = "{";
    for (const Field& f : fields) {
      const bool finite = std::isfinite(std::strtod(f.value.c_str(), nullptr));
      line += jsonString(f.key) + ": " + (finite ? f.value : "null") + ", ";
    }
    line += "\"pass\": " + std::string(pass ? "true" : "false") +
            ", \"reason\": " + jsonString(reason) + "}";
    std::cout << line << "\n";
  }
  else {
    for (const Field& f : fields)
      std::cout << f.key << ": " << f.value << "\n";
    std::cout << "pass: " << (pass ? "true" : "false") << "\n";
    if (!pass)
      std::cout << "reason: " << reason << "\n";
  }
  std::cout.flush();
  if (!std::cout)
    return fail(kExitBadFile, "cannot write the output");
  return EXIT_SUCCESS;
}
