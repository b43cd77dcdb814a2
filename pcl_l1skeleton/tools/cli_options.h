/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * Command line of the pcl_l1_skeleton tool: options, strict value parsing, usage text.
 */
#pragma once

#include <pcl_l1skeleton/l1_medial_skeleton.h>

#include <pcl/point_types.h>

#include <string>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace cli
{
/** \brief The algorithm as the tool runs it. */
using Skeletonizer = pcl::L1MedialSkeleton<pcl::PointXYZ>;

/** \brief What the command line asks for besides the algorithm's parameters. */
struct CommandLine
{
  std::string input;    //!< the point cloud to read
  std::string output;   //!< the skeleton to write
  bool quiet = false;   //!< no progress lines on stderr
  bool help = false;    //!< print the usage and stop
  bool version = false; //!< print the version and stop
};

/** \brief Parse the arguments (without the program name). Options may come before, between
 *  or after INPUT and OUTPUT, as `--name VALUE` or `--name=VALUE`; `--` ends the options.
 *  Every number must be the whole token and finite. Parsing stops at --help or --version,
 *  which need no positional arguments.
 * \param[in] args the arguments, argv[1] to argv[argc - 1]
 * \param[out] command the positional arguments and the tool's own switches
 * \param[in,out] skeletonizer receives every algorithm option through its setter
 * \param[out] error a message naming the offending option or argument, when false is returned
 * \return false on an unknown option, a missing or malformed value, or when INPUT and OUTPUT
 *  are not exactly two positional arguments; the parameters' ranges are not checked here
 *  (Parameters::validate does that) */
bool
parseCommandLine(const std::vector<std::string>& args,
                 CommandLine& command,
                 Skeletonizer& skeletonizer,
                 std::string& error);

/** \brief The usage text: synopsis, formats, and every option with its meaning and its
 *  default, read from a default-constructed Skeletonizer's getters.
 * \param[in] program the name to show in the synopsis */
std::string
usage(const std::string& program);

} // namespace cli
} // namespace l1skeleton
} // namespace pcl
