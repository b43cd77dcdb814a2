/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * pcl_l1_skeleton INPUT OUTPUT [options]: reads a point cloud, computes its L1-medial
 * skeleton and writes the skeleton graph. Every check that does not need the result (the
 * command line, the parameters, the output path) is made before the algorithm runs, so a
 * long run never ends in a refusal; nothing is written unless the whole run succeeds.
 */
#include "cli_options.h"
#include "cli_progress.h"
#include "cli_summary.h"

#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/skeleton_io.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;
namespace cli = pcl::l1skeleton::cli;
namespace l1io = pcl::l1skeleton::io;

namespace
{
constexpr int kExitSuccess = 0;
constexpr int kExitFailure = 1; //!< input, output or algorithm failure
constexpr int kExitUsage = 2;   //!< bad command line or parameter

const char* const kProgram = "pcl_l1_skeleton";

int
usageError(const std::string& message)
{
  std::cerr << kProgram << ": " << message << "\n"
            << "Try '" << kProgram << " --help' for the options.\n";
  return kExitUsage;
}

int
failure(const std::string& message)
{
  std::cerr << kProgram << ": " << message << "\n";
  return kExitFailure;
}

/** The path as the file system resolves it, or the path itself when that fails, so that two
 *  spellings of one file (./a.ply, dir/../a.ply, a symbolic link) compare equal. */
fs::path
resolved(const std::string& path)
{
  std::error_code ec;
  fs::path result = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::path(path) : result;
}

/** Check everything about OUTPUT that can be checked before running: a known skeleton
 *  format, an existing folder, not a folder itself, and not the input file under any name
 *  (a hard link included). */
bool
checkOutput(const std::string& input, const std::string& output, std::string& error)
{
  const std::string extension = l1io::extensionOf(output);
  if (extension != ".ply" && extension != ".obj" && extension != ".pcd") {
    error = output + ": unknown output extension '" + extension +
            "' (expected .ply, .obj or .pcd)";
    return false;
  }
  std::error_code ec;
  const fs::path parent = fs::path(output).parent_path();
  const fs::path folder = parent.empty() ? fs::path(".") : parent;
  if (!fs::is_directory(folder, ec)) {
    error = output + ": the output folder '" + folder.string() +
            "' does not exist (or is not a folder)";
    return false;
  }
  if (fs::is_directory(output, ec)) {
    error = output + ": the output path is a folder";
    return false;
  }
  const bool same = resolved(input) == resolved(output) ||
                    (fs::exists(output, ec) && fs::equivalent(input, output, ec));
  if (same) {
    error = output + ": the output is the input file; refusing to overwrite the input";
    return false;
  }
  return true;
}

/** Check that INPUT names a regular file (a symbolic link to one is fine): a folder would
 *  give the reader's less clear error, and a pipe or a device (/dev/zero) would be read
 *  forever. */
bool
checkInput(const std::string& input, std::string& error)
{
  std::error_code ec;
  const fs::file_status status = fs::status(input, ec);
  if (!fs::exists(status)) {
    error = input + ": no such file";
    return false;
  }
  if (fs::is_directory(status)) {
    error = input + ": is a folder, not a point cloud file";
    return false;
  }
  if (!fs::is_regular_file(status)) {
    error = input + ": is not a regular file (a pipe, socket or device)";
    return false;
  }
  return true;
}

void
printSummary(const std::string& input,
             std::size_t points,
             std::size_t finite_points,
             const cli::SkeletonSummary& s,
             double seconds,
             const std::string& output)
{
  char time[32];
  std::snprintf(time, sizeof(time), "%.3f", seconds);
  std::cout << "input: " << input << "\n"
            << "input_points: " << points << "\n"
            << "points_used: " << finite_points << "\n"
            << "nodes: " << s.nodes << "\n"
            << "edges: " << s.edges << "\n"
            << "branches: " << s.branches << "\n"
            << "junctions: " << s.junctions << "\n"
            << "ends: " << s.ends << "\n"
            << "components: " << s.components << "\n"
            << "loops: " << s.loops << "\n"
            << "time_s: " << time << "\n"
            << "output: " << output << "\n";
}

int
run(const std::vector<std::string>& args)
{
  cli::CommandLine command;
  cli::Skeletonizer skeletonizer;
  std::string error;
  if (!cli::parseCommandLine(args, command, skeletonizer, error))
    return usageError(error);
  if (command.help) {
    std::cout << cli::usage(kProgram);
    return kExitSuccess;
  }
  if (command.version) {
    std::cout << kProgram << " " << PCL_L1SKELETON_VERSION << "\n";
    return kExitSuccess;
  }
  const std::string invalid = skeletonizer.getParameters().validate();
  if (!invalid.empty())
    return usageError("invalid parameter: " + invalid);

  if (!checkInput(command.input, error) || !checkOutput(command.input, command.output, error))
    return failure(error);

  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (!l1io::readPointCloud(command.input, *cloud, error))
    return failure(error);
  std::size_t finite = 0;
  for (const auto& p : *cloud)
    finite += pcl::isFinite(p) ? 1 : 0;
  if (finite == 0)
    return failure(command.input + ": the cloud has no finite point");

  // compute() explains its failures with PCL_ERROR only: it must not be silenced.
  if (pcl::console::getVerbosityLevel() < pcl::console::L_ERROR)
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  if (!command.quiet)
    skeletonizer.setObserver([](const pcl::ContractionState& state) {
      const std::string line = cli::stageLine(state);
      if (!line.empty())
        std::cerr << line << std::endl; // flushed: the user follows a long run
    });
  skeletonizer.setInputCloud(cloud);

  pcl::CurveSkeleton skeleton;
  const auto start = std::chrono::steady_clock::now();
  const bool ok = skeletonizer.compute(skeleton);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!ok)
    return failure(command.input + ": no skeleton could be computed (reason above); "
                                   "nothing written");
  if (!l1io::writeSkeleton(command.output, skeleton, error))
    return failure(error);

  printSummary(command.input, cloud->size(), finite, cli::summarize(skeleton), seconds,
               command.output);
  return kExitSuccess;
}

} // namespace

int
main(int argc, char** argv)
{
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  }
  catch (const std::exception& e) {
    // Out of memory on a huge cloud, mostly: a message, never an abort.
    return failure(std::string("unexpected error: ") + e.what());
  }
}
