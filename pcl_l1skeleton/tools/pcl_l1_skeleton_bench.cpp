/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * pcl_l1_skeleton_bench: time, peak memory and quality of the method on synthetic scans of
 * growing size and on real scans, printed as a Markdown document (docs/benchmark.md).
 *
 * Every run happens in a forked child, so that its peak resident set size can be read from
 * wait4() and a run that takes too long can be killed. The command-line tool is timed as
 * well, as the process a user starts, on the same scan. The parent never enters an OpenMP
 * region (it only builds inputs and scores skeletons), because libgomp cannot be used in a
 * child forked after the parent started its thread pool.
 */
#include <pcl_l1skeleton/common/grid_search.h>
#include <pcl_l1skeleton/evaluation/report_table.h>
#include <pcl_l1skeleton/evaluation/skeleton_metrics.h>
#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/skeleton_io.h>
#include <pcl_l1skeleton/io/text_utils.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>
#include <pcl_l1skeleton/skeletonizer.h>
#include <pcl_l1skeleton/synthetic/degradation.h>
#include <pcl_l1skeleton/synthetic/scan.h>
#include <pcl_l1skeleton/synthetic/shapes.h>
#include <pcl_l1skeleton/synthetic/to_curve_skeleton.h>

#include <pcl/common/point_tests.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace l1 = pcl::l1skeleton;
namespace synthetic = pcl::l1skeleton::synthetic;
namespace evaluation = pcl::l1skeleton::evaluation;
namespace fs = std::filesystem;

namespace
{
constexpr int kExitFailure = 1;
constexpr int kExitBadOption = 2;
constexpr double kMiB = 1024.0 * 1024.0;

using Clock = std::chrono::steady_clock;

double
secondsSince(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// --- options ------------------------------------------------------------------------------

struct Options
{
  std::vector<std::size_t> sizes{10000, 30000, 100000, 300000, 1000000};
  std::vector<synthetic::Shape> shapes{synthetic::Shape::Torus, synthetic::Shape::Tree};
  std::string degradation = "noise";
  int repeat = 3;
  double budget = 0.0; // seconds; 0 = no limit
  int threads = 0;
  std::uint64_t seed = 0;
  double timeout = 120.0;
  std::string data = PCL_L1SKELETON_BENCH_DATA_DIR;
  bool use_data = true;
  std::string cli = PCL_L1SKELETON_BENCH_CLI; //!< the command-line tool; empty: not timed
};

void
printUsage(std::ostream& out)
{
  std::string presets;
  for (const std::string& name : synthetic::degradationPresetNames())
    presets += (presets.empty() ? "" : "|") + name;
  out << "Usage: pcl_l1_skeleton_bench [options]\n"
         "\n"
         "Time the L1-medial skeleton end to end (pcl::L1MedialSkeleton<pcl::PointXYZ>::compute)\n"
         "and per phase (pcl::l1skeleton::skeletonize), with its peak memory and the quality of\n"
         "the skeleton against the true centerline, on synthetic scans and on real scans.\n"
         "Prints a Markdown document on standard output, progress on standard error.\n"
         "\n"
         "Options:\n"
         "  --sizes N,N,...      points of the synthetic scans\n"
         "                       (default 10000,30000,100000,300000,1000000)\n"
         "  --shapes S,S,...     synthetic shapes (default torus,tree)\n"
         "  --degradation NAME   scan defects: "
      << presets
      << " (default noise)\n"
         "  --repeat R           runs of each path per case; times are medians (default 3)\n"
         "  --budget SECONDS     start another repeat of a case only while its runs so far\n"
         "                       took less than this in all; 0 for no limit (default 0)\n"
         "  --threads T          threads of the method, 0 for all cores (default 0)\n"
         "  --seed S             seed of the scans and of the method (default 0)\n"
         "  --timeout SECONDS    a run taking longer is killed, and the larger sizes of the\n"
         "                       same shape are skipped (default 120)\n"
         "  --data DIR           real scans (.ply, .pcd, .xyz, .txt, .csv) to time as well\n"
         "                       (default "
      << PCL_L1SKELETON_BENCH_DATA_DIR
      << ", skipped when absent)\n"
         "  --no-data            no real scans\n"
         "  --cli PATH           the command-line tool to time end to end on each scan\n"
         "                       (default "
      << (std::string(PCL_L1SKELETON_BENCH_CLI).empty() ? "none" : PCL_L1SKELETON_BENCH_CLI)
      << ")\n"
         "  --no-cli             do not time the command-line tool\n"
         "  --help               show this help\n"
         "\n"
         "Exit status: 0 when every case was run (whatever its time or quality), 1 when an\n"
         "input could not be made or read, 2 for bad options.\n";
}

int
fail(int status, const std::string& message)
{
  std::cerr << "pcl_l1_skeleton_bench: " << message << "\n";
  if (status == kExitBadOption)
    std::cerr << "Run pcl_l1_skeleton_bench --help for the usage.\n";
  return status;
}

/** \brief Parse all of text as an unsigned integer in [lo, hi]. */
bool
parseUnsigned(const std::string& text, std::uint64_t lo, std::uint64_t hi, std::uint64_t& value)
{
  std::uint64_t v = 0;
  if (!pcl::l1skeleton::io::parseUnsigned(text, v) || v < lo || v > hi)
    return false;
  value = v;
  return true;
}

std::vector<std::string>
splitCommas(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ','))
    parts.push_back(part);
  if (!text.empty() && text.back() == ',')
    parts.emplace_back();
  return parts;
}

/** \brief Parse the command line. Returns an empty string on success, else the error. */
std::string
parseOptions(int argc, char** argv, Options& o, bool& help)
{
  help = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      help = true;
      return "";
    }
    if (arg == "--no-data") {
      o.use_data = false;
      continue;
    }
    if (arg == "--no-cli") {
      o.cli.clear();
      continue;
    }
    if (arg != "--sizes" && arg != "--shapes" && arg != "--degradation" && arg != "--repeat" &&
        arg != "--budget" && arg != "--threads" && arg != "--seed" && arg != "--timeout" &&
        arg != "--data" && arg != "--cli")
      return "unknown option " + arg;
    if (i + 1 >= argc)
      return "option " + arg + " needs a value";
    const std::string value = argv[++i];
    const std::string bad = "invalid value '" + value + "' for " + arg;
    std::uint64_t u = 0;
    if (arg == "--sizes") {
      o.sizes.clear();
      for (const std::string& part : splitCommas(value)) {
        // At least 100 points: fewer cannot make a skeleton; at most what an int indexes.
        if (!parseUnsigned(part, 100, std::numeric_limits<int>::max(), u))
          return bad + " (expected comma-separated point counts from 100 to 2^31-1)";
        o.sizes.push_back(static_cast<std::size_t>(u));
      }
    }
    else if (arg == "--shapes") {
      o.shapes.clear();
      for (const std::string& part : splitCommas(value)) {
        synthetic::Shape shape;
        if (!synthetic::shapeFromName(part, shape))
          return bad + " (unknown shape '" + part + "')";
        o.shapes.push_back(shape);
      }
    }
    else if (arg == "--degradation") {
      synthetic::Degradation d;
      if (!synthetic::degradationPreset(value, d))
        return bad + " (not a degradation preset)";
      o.degradation = value;
    }
    else if (arg == "--repeat") {
      if (!parseUnsigned(value, 1, 1000, u))
        return bad + " (expected an integer from 1 to 1000)";
      o.repeat = static_cast<int>(u);
    }
    else if (arg == "--threads") {
      if (!parseUnsigned(value, 0, 1024, u))
        return bad + " (expected an integer from 0 to 1024)";
      o.threads = static_cast<int>(u);
    }
    else if (arg == "--seed") {
      if (!parseUnsigned(value, 0, std::numeric_limits<std::uint64_t>::max(), u))
        return bad + " (expected a non-negative integer)";
      o.seed = u;
    }
    else if (arg == "--timeout" || arg == "--budget") {
      char* end = nullptr;
      errno = 0;
      const double t = std::strtod(value.c_str(), &end);
      const bool zero_allowed = arg == "--budget";
      if (value.empty() || errno != 0 || end != value.c_str() + value.size() ||
          !std::isfinite(t) || t < 0.0 || (t == 0.0 && !zero_allowed))
        return bad + (zero_allowed ? " (expected a number of seconds, >= 0)"
                                   : " (expected a positive number of seconds)");
      (arg == "--timeout" ? o.timeout : o.budget) = t;
    }
    else if (arg == "--cli") {
      if (value.empty())
        return bad + " (expected the path of pcl_l1_skeleton)";
      o.cli = value;
    }
    else {
      if (value.empty())
        return bad + " (expected a folder)";
      o.data = value;
      o.use_data = true;
    }
  }
  return "";
}

// --- one input: the cloud as the template gets it and as the core gets it ------------------

/** \brief A case's input, held by the parent so that every child inherits the same memory. */
struct Input
{
  std::string name;                               //!< shape or file name
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;      //!< what compute() reads
  l1::Points points;                              //!< finite points, shifted, in double
  Eigen::Vector3d offset = Eigen::Vector3d::Zero(); //!< the shift (bounding-box centre)
  double spacing = 0.0;                           //!< d_bb / cbrt(n), as the template computes it
  std::optional<pcl::CurveSkeleton> truth;        //!< true centerline, for synthetic scans
  std::string file;                               //!< the scan as a file, for the CLI
};

/** \brief The core's input made exactly as L1MedialSkeleton::compute makes it from the cloud
 *  (finite points, double, shifted to the centre of their bounding box), so that both paths
 *  skeletonize the same points. */
void
prepareCoreInput(Input& input)
{
  l1::Points raw;
  raw.reserve(input.cloud->size());
  for (const auto& p : *input.cloud)
    if (pcl::isFinite(p))
      raw.emplace_back(p.x, p.y, p.z);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (const auto& v : raw) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  input.offset = raw.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.5 * (lo + hi));
  input.spacing = raw.empty() ? 0.0 : (hi - lo).norm() / std::cbrt(static_cast<double>(raw.size()));
  input.points.clear();
  input.points.reserve(raw.size());
  for (const auto& v : raw)
    input.points.push_back(v - input.offset);
}

// --- a run in a child process -------------------------------------------------------------

enum class Path
{
  Core,    //!< GridSearch + skeletonize on the prepared points
  Compute, //!< L1MedialSkeleton<PointXYZ>::compute on the cloud
  Idle     //!< nothing: the baseline of the memory
};

/** \brief The fixed-size part of what a child sends back. */
struct RunHeader
{
  int ok = 0;
  double wall = 0.0;
  l1::PhaseTimes times;
  int stages = 0, iterations = 0, samples = 0;
  std::uint64_t nodes = 0, edges = 0, error_size = 0;
};

/** \brief What the parent learns of a run. */
struct RunResult
{
  enum class Status
  {
    Done,
    Failed,
    TimedOut,
    Crashed
  } status = Status::Crashed;
  std::string error;
  RunHeader header;
  std::vector<double> nodes; //!< 3 per node, in the frame of the input cloud
  std::vector<int> edges;    //!< 2 per edge
  double max_rss_bytes = 0.0; //!< peak RSS of the child; runCase subtracts the idle child's
  double cpu_seconds = 0.0;
};

bool
writeAll(int fd, const void* data, std::size_t size)
{
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t w = ::write(fd, p, size);
    if (w < 0 && errno == EINTR)
      continue;
    if (w <= 0)
      return false;
    p += w;
    size -= static_cast<std::size_t>(w);
  }
  return true;
}

/** \brief The body of a child: run one path on the inherited input and send the outcome. */
void
runInChild(const Input& input, Path path, const l1::Parameters& params, int fd)
{
  RunHeader h;
  std::vector<double> nodes;
  std::vector<int> edges;
  std::string error;
  if (path == Path::Core) {
    const auto t0 = Clock::now();
    // The search the template builds when none is injected: 0.25 d_bb / cbrt(n).
    const l1::GridSearch search(input.points, 0.25 * input.spacing);
    l1::SkeletonizerResult result;
    h.ok = l1::skeletonize(input.points, search, params, nullptr, result, error) ? 1 : 0;
    h.wall = secondsSince(t0);
    h.times = result.times;
    h.stages = result.stages;
    h.iterations = result.iterations;
    h.samples = result.samples;
    for (const auto& v : result.graph.nodes)
      for (int k = 0; k < 3; ++k)
        nodes.push_back(v[k] + input.offset[k]);
    for (const auto& e : result.graph.edges)
      edges.insert(edges.end(), {e[0], e[1]});
  }
  else if (path == Path::Compute) {
    const auto t0 = Clock::now();
    pcl::L1MedialSkeleton<pcl::PointXYZ> method;
    method.setInputCloud(input.cloud);
    method.setParameters(params);
    pcl::CurveSkeleton skeleton;
    h.ok = method.compute(skeleton) ? 1 : 0;
    h.wall = secondsSince(t0);
    if (!h.ok)
      error = "L1MedialSkeleton::compute failed (see its PCL_ERROR message)";
    for (const auto& p : skeleton.nodes)
      nodes.insert(nodes.end(), {p.x, p.y, p.z});
    for (const auto& e : skeleton.edges)
      edges.insert(edges.end(),
                   {static_cast<int>(e.vertices.at(0)), static_cast<int>(e.vertices.at(1))});
  }
  h.nodes = nodes.size() / 3;
  h.edges = edges.size() / 2;
  h.error_size = error.size();
  const bool sent = writeAll(fd, &h, sizeof(h)) &&
                    writeAll(fd, nodes.data(), nodes.size() * sizeof(double)) &&
                    writeAll(fd, edges.data(), edges.size() * sizeof(int)) &&
                    writeAll(fd, error.data(), error.size());
  ::close(fd);
  // _exit: the parent's stdio buffers and static destructors are not the child's to run.
  ::_exit(sent ? 0 : 3);
}

/** \brief A pipe and a child process: returns the child's pid (0 in the child, which keeps
 *  the write end fds[1]; the parent keeps the read end fds[0]), or -1 with error set. */
pid_t
forkWithPipe(int (&fds)[2], std::string& error)
{
  if (::pipe(fds) != 0) {
    error = std::string("pipe failed: ") + std::strerror(errno);
    return -1;
  }
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    error = std::string("fork failed: ") + std::strerror(errno);
    return -1;
  }
  if (pid == 0)
    ::close(fds[0]);
  else
    ::close(fds[1]);
  return pid;
}

/** \brief Read fd until its end of file (every writer gone), appending to bytes unless it is
 *  null, or until timeout seconds after start; closes fd. Returns false on the timeout. */
bool
readUntilEnd(int fd, Clock::time_point start, double timeout, std::string* bytes)
{
  bool in_time = true;
  char buffer[65536];
  for (;;) {
    const double left = timeout - secondsSince(start);
    if (left <= 0.0) {
      in_time = false;
      break;
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::ceil(left * 1000.0)));
    if (ready < 0 && errno == EINTR)
      continue;
    if (ready == 0)
      continue; // the deadline is checked at the top
    const ssize_t got = ::read(fd, buffer, sizeof(buffer));
    if (got < 0 && errno == EINTR)
      continue;
    if (got <= 0)
      break; // end of file: the child is done (or dead)
    if (bytes)
      bytes->append(buffer, static_cast<std::size_t>(got));
  }
  ::close(fd);
  return in_time;
}

/** \brief Fork a child for one run, collect what it sends within the timeout, and read its
 *  peak resident set size and CPU time from wait4(). */
RunResult
runForked(const Input& input, Path path, const l1::Parameters& params, double timeout)
{
  RunResult r;
  int fds[2];
  const pid_t pid = forkWithPipe(fds, r.error);
  if (pid < 0)
    return r;
  if (pid == 0)
    runInChild(input, path, params, fds[1]);
  std::string bytes;
  const bool timed_out = !readUntilEnd(fds[0], Clock::now(), timeout, &bytes);
  if (timed_out)
    ::kill(pid, SIGKILL);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  r.max_rss_bytes = static_cast<double>(usage.ru_maxrss) * 1024.0; // Linux: KiB
  r.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                  1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (timed_out) {
    r.status = RunResult::Status::TimedOut;
    return r;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    r.status = RunResult::Status::Crashed;
    r.error = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                  : "exit status " + std::to_string(WEXITSTATUS(status));
    return r;
  }
  if (path == Path::Idle) {
    r.status = RunResult::Status::Done;
    return r;
  }
  // The child sent a header, the nodes, the edges and the error text, in that order.
  if (bytes.size() < sizeof(RunHeader)) {
    r.error = "the run sent " + std::to_string(bytes.size()) + " bytes, less than its header";
    return r;
  }
  std::memcpy(&r.header, bytes.data(), sizeof(RunHeader));
  const RunHeader& h = r.header;
  const std::size_t expected = sizeof(RunHeader) + h.nodes * 3 * sizeof(double) +
                               h.edges * 2 * sizeof(int) + h.error_size;
  if (bytes.size() != expected) {
    r.error = "the run sent " + std::to_string(bytes.size()) + " bytes, expected " +
              std::to_string(expected);
    return r;
  }
  const char* p = bytes.data() + sizeof(RunHeader);
  r.nodes.resize(h.nodes * 3);
  std::memcpy(r.nodes.data(), p, r.nodes.size() * sizeof(double));
  p += r.nodes.size() * sizeof(double);
  r.edges.resize(h.edges * 2);
  std::memcpy(r.edges.data(), p, r.edges.size() * sizeof(int));
  p += r.edges.size() * sizeof(int);
  r.error.assign(p, h.error_size);
  r.status = h.ok ? RunResult::Status::Done : RunResult::Status::Failed;
  return r;
}

std::string
format(const char* pattern, double value);

/** \brief What the parent learns of a run of the command-line tool. */
struct CliResult
{
  bool ok = false;
  bool timed_out = false;
  std::string error;
  double wall = 0.0; //!< from fork to exit
  pcl::CurveSkeleton skeleton;
};

/** \brief Run `cli input output --quiet --threads T --seed S` as a process, as a user does,
 *  and read back the skeleton it wrote. Its own output goes to /dev/null. The process holds
 *  the write end of a pipe (inherited through exec) and never writes to it: the read end
 *  sees the end of file when the process is gone, within the timeout or not. */
CliResult
runCli(const std::string& cli,
       const std::string& input,
       const std::string& output,
       const Options& o,
       double timeout)
{
  CliResult r;
  std::error_code ec;
  fs::remove(output, ec);
  const std::string threads = std::to_string(o.threads), seed = std::to_string(o.seed);
  std::vector<const char*> args{cli.c_str(), input.c_str(), output.c_str(), "--quiet",
                                "--threads", threads.c_str(), "--seed", seed.c_str(), nullptr};
  int fds[2];
  const auto start = Clock::now();
  const pid_t pid = forkWithPipe(fds, r.error);
  if (pid < 0)
    return r;
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, STDIN_FILENO);
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    ::execv(cli.c_str(), const_cast<char* const*>(args.data()));
    ::_exit(127); // not started: the parent reports the status
  }
  r.timed_out = !readUntilEnd(fds[0], start, timeout, nullptr);
  if (r.timed_out)
    ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.wall = secondsSince(start);
  if (r.timed_out) {
    r.error = "timed out after " + format("%g", timeout) + " s";
    return r;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    r.error = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                  : "exit status " + std::to_string(WEXITSTATUS(status)) +
                                        (WEXITSTATUS(status) == 127 ? " (not started)" : "");
    return r;
  }
  std::string error;
  if (!l1::io::readSkeletonPLY(output, r.skeleton, error)) {
    r.error = "its output cannot be read: " + error;
    return r;
  }
  r.ok = true;
  return r;
}

// --- a case: the repeated runs of both paths on one input ---------------------------------

double
median(std::vector<double> v)
{
  if (v.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct CaseResult
{
  std::string failure; //!< why the case has no figures (timeout, error); empty when done
  bool timed_out = false;
  std::size_t points = 0;
  int runs = 0; //!< runs of each path
  double compute_wall = 0.0, core_wall = 0.0, compute_cpu = 0.0;
  l1::PhaseTimes phases; //!< medians, core path
  int stages = 0, iterations = 0, samples = 0;
  double compute_peak = 0.0, core_peak = 0.0; //!< bytes above the idle child's
  bool same_skeleton = true;                  //!< both paths and all repeats agree
  pcl::CurveSkeleton skeleton;                //!< the compute path's skeleton, first run
  double cli_wall = std::numeric_limits<double>::quiet_NaN(); //!< median; NaN: not timed
  bool cli_same = true; //!< every run of the command-line tool wrote the compute path's graph
};

pcl::CurveSkeleton
toSkeleton(const RunResult& r)
{
  pcl::CurveSkeleton s;
  for (std::size_t v = 0; v + 2 < r.nodes.size(); v += 3)
    s.nodes.push_back(pcl::PointXYZ(static_cast<float>(r.nodes[v]),
                                    static_cast<float>(r.nodes[v + 1]),
                                    static_cast<float>(r.nodes[v + 2])));
  using VertexIndex = decltype(pcl::Vertices::vertices)::value_type;
  for (std::size_t e = 0; e + 1 < r.edges.size(); e += 2) {
    pcl::Vertices edge;
    edge.vertices = {static_cast<VertexIndex>(r.edges[e]), static_cast<VertexIndex>(r.edges[e + 1])};
    s.edges.push_back(edge);
  }
  return s;
}

/** \brief Whether two graphs are the same: the same nodes (compared as floats, the
 *  precision of the template's output and of the tool's file) and edges, in the same order. */
bool
sameGraph(const pcl::CurveSkeleton& a, const pcl::CurveSkeleton& b)
{
  if (a.nodes.size() != b.nodes.size() || a.edges.size() != b.edges.size())
    return false;
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    if (a.nodes[i].x != b.nodes[i].x || a.nodes[i].y != b.nodes[i].y || a.nodes[i].z != b.nodes[i].z)
      return false;
  for (std::size_t e = 0; e < a.edges.size(); ++e)
    if (a.edges[e].vertices != b.edges[e].vertices)
      return false;
  return true;
}

std::string
describe(const RunResult& r, double timeout)
{
  switch (r.status) {
  case RunResult::Status::TimedOut: {
    char text[64];
    char used[96];
    std::snprintf(text, sizeof(text), "timed out after %g s", timeout);
    std::snprintf(used, sizeof(used), " (had used %.0f MiB above the input and %.0f s CPU)",
                  r.max_rss_bytes / kMiB, r.cpu_seconds);
    return text + std::string(used);
  }
  case RunResult::Status::Failed:
    return "failed: " + r.error;
  case RunResult::Status::Crashed:
    return "crashed: " + r.error;
  case RunResult::Status::Done:
    break;
  }
  return "";
}

CaseResult
runCase(const Input& input, const Options& o, const l1::Parameters& params, const fs::path& scratch)
{
  CaseResult c;
  c.points = input.points.size();
  // The idle child holds what every run child inherits (the inputs, the parent's heap) and
  // nothing else: its peak is the baseline that is subtracted.
  // It exits at once; the timeout, meant for the method, does not apply to it.
  const RunResult idle = runForked(input, Path::Idle, params, std::max(o.timeout, 60.0));
  if (idle.status != RunResult::Status::Done) {
    c.failure = "baseline child " + describe(idle, o.timeout);
    return c;
  }
  std::vector<RunResult> core, compute;
  std::vector<double> core_wall, compute_wall, compute_cpu, cli_wall;
  std::vector<CliResult> cli_runs;
  std::map<std::string, std::vector<double>> phase;
  const auto start = Clock::now();
  for (int k = 0; k < o.repeat; ++k) {
    if (k > 0 && o.budget > 0.0 && secondsSince(start) >= o.budget)
      break;
    // Alternate the paths so that a change of the machine's load hits both alike.
    for (const Path path : {Path::Core, Path::Compute}) {
      std::cerr << "  " << input.name << " " << c.points << " points: "
                << (path == Path::Core ? "core" : "compute") << " run " << k + 1 << "/"
                << o.repeat << std::flush;
      RunResult r = runForked(input, path, params, o.timeout);
      r.max_rss_bytes -= idle.max_rss_bytes;
      std::cerr << " " << (r.status == RunResult::Status::Done ? "" : describe(r, o.timeout))
                << (r.status == RunResult::Status::Done ? std::to_string(r.header.wall) + " s" : "")
                << "\n";
      if (r.status != RunResult::Status::Done) {
        c.failure = std::string(path == Path::Core ? "core " : "compute ") + describe(r, o.timeout);
        c.timed_out = r.status == RunResult::Status::TimedOut;
        return c;
      }
      auto& runs = path == Path::Core ? core : compute;
      runs.push_back(std::move(r));
    }
    if (!o.cli.empty() && !input.file.empty()) {
      std::cerr << "  " << input.name << " " << c.points << " points: cli run " << k + 1 << "/"
                << o.repeat << std::flush;
      CliResult r = runCli(o.cli, input.file, (scratch / "skeleton.ply").string(), o, o.timeout);
      std::cerr << " " << (r.ok ? std::to_string(r.wall) + " s" : r.error) << "\n";
      if (!r.ok) {
        c.failure = "cli " + r.error;
        c.timed_out = r.timed_out;
        return c;
      }
      cli_wall.push_back(r.wall);
      cli_runs.push_back(std::move(r));
    }
    const RunResult& rc = core.back();
    const RunResult& rt = compute.back();
    core_wall.push_back(rc.header.wall);
    compute_wall.push_back(rt.header.wall);
    compute_cpu.push_back(rt.cpu_seconds);
    const l1::PhaseTimes& t = rc.header.times;
    phase["density"].push_back(t.density);
    phase["contraction"].push_back(t.contraction);
    phase["branches"].push_back(t.branches);
    phase["graph"].push_back(t.graph);
    phase["recentering"].push_back(t.recentering);
    phase["total"].push_back(t.total);
    c.core_peak = std::max(c.core_peak, rc.max_rss_bytes);
    c.compute_peak = std::max(c.compute_peak, rt.max_rss_bytes);
    if (k == 0)
      c.skeleton = toSkeleton(compute.front()); // what every run must return
    c.same_skeleton = c.same_skeleton && sameGraph(toSkeleton(rc), c.skeleton) &&
                      sameGraph(toSkeleton(rt), c.skeleton);
  }
  c.runs = static_cast<int>(core_wall.size());
  c.core_wall = median(core_wall);
  c.compute_wall = median(compute_wall);
  c.compute_cpu = median(compute_cpu);
  c.phases.density = median(phase["density"]);
  c.phases.contraction = median(phase["contraction"]);
  c.phases.branches = median(phase["branches"]);
  c.phases.graph = median(phase["graph"]);
  c.phases.recentering = median(phase["recentering"]);
  c.phases.total = median(phase["total"]);
  c.stages = core.front().header.stages;
  c.iterations = core.front().header.iterations;
  c.samples = core.front().header.samples;
  if (!cli_wall.empty())
    c.cli_wall = median(cli_wall);
  for (const CliResult& r : cli_runs)
    c.cli_same = c.cli_same && sameGraph(r.skeleton, c.skeleton);
  return c;
}

// --- the Markdown document ----------------------------------------------------------------

std::string
format(const char* pattern, double value)
{
  char text[64];
  std::snprintf(text, sizeof(text), pattern, value);
  return text;
}

std::string
seconds(double s)
{
  return format(s < 10.0 ? "%.3f" : "%.1f", s);
}

std::string
firstLineOf(const std::string& path, const std::string& key)
{
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (key.empty() || line.compare(0, key.size(), key) == 0)
      return line;
  return "";
}

/** \brief The 1-minute load average, from /proc/loadavg ("?" elsewhere). */
std::string
loadAverage()
{
  const std::string line = firstLineOf("/proc/loadavg", "");
  return line.empty() ? "?" : line.substr(0, line.find(' '));
}

std::string
cpuModel()
{
  const std::string line = firstLineOf("/proc/cpuinfo", "model name");
  const std::size_t colon = line.find(':');
  return colon == std::string::npos ? "unknown CPU" : line.substr(colon + 2);
}

const char* const kSyntheticHeader =
    "| shape | points | runs | compute s | cli s | core s | cpu s | µs/point | density s | contraction s | "
    "branches s | graph s | recentering s | other s | stages | iterations | samples | "
    "peak MiB | bytes/point | core MiB | coverage | precision | centring | length | components | "
    "loops | junctions | ends | pass |";
const char* const kSyntheticRule =
    "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    "---:|---:|---:|---:|---:|---:|---:|---:|---:|---|";
constexpr int kSyntheticColumns = 29;

/** \brief The timing and memory cells shared by both tables (shape and points excluded). */
std::vector<std::string>
timingCells(const CaseResult& c)
{
  const l1::PhaseTimes& t = c.phases;
  const double other =
      t.total - (t.density + t.contraction + t.branches + t.graph + t.recentering);
  const double n = static_cast<double>(c.points);
  return {std::to_string(c.runs),
          seconds(c.compute_wall),
          std::isnan(c.cli_wall) ? "–" : seconds(c.cli_wall),
          seconds(c.core_wall),
          seconds(c.compute_cpu),
          format("%.1f", 1e6 * c.compute_wall / n),
          seconds(t.density),
          seconds(t.contraction),
          seconds(t.branches),
          seconds(t.graph),
          seconds(t.recentering),
          seconds(std::max(0.0, other)),
          std::to_string(c.stages),
          std::to_string(c.iterations),
          std::to_string(c.samples),
          format("%.1f", c.compute_peak / kMiB),
          format("%.0f", c.compute_peak / n),
          format("%.1f", c.core_peak / kMiB)};
}

std::string
row(const std::vector<std::string>& cells)
{
  std::string line = "|";
  for (const std::string& cell : cells)
    line += " " + cell + " |";
  return line;
}

/** \brief A row that says why a case has no figures, padded to the table's width. */
std::string
failureRow(const std::string& name, std::size_t points, const std::string& why, int columns)
{
  std::vector<std::string> cells{name, std::to_string(points), why};
  while (static_cast<int>(cells.size()) < columns)
    cells.emplace_back("–");
  return row(cells);
}

std::string
commandLine(int argc, char** argv)
{
  std::string line = "pcl_l1_skeleton_bench";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool plain = !arg.empty() && arg.find_first_of(" \t'\"$\\") == std::string::npos;
    line += " " + (plain ? arg : "'" + arg + "'");
  }
  return line;
}

/** \brief The real scans of a folder, sorted by name: files whose extension the reader
 *  knows. */
std::vector<fs::path>
realScans(const std::string& folder)
{
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string ext = l1::io::extensionOf(entry.path().string());
    if (entry.is_regular_file(ec) &&
        (ext == ".ply" || ext == ".pcd" || ext == ".xyz" || ext == ".txt" || ext == ".csv"))
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void
printLegend(std::ostream& out)
{
  out << "## How to read the tables\n"
         "\n"
         "- **runs**: runs of each path; the times are their medians.\n"
         "- **compute s**: wall time of `pcl::L1MedialSkeleton<pcl::PointXYZ>::compute`, the "
         "user's path: checks, copy to double, shift, grid search, the method, conversion of the "
         "output. Median of the runs. **µs/point** is it divided by the number of points; constant "
         "µs/point means linear scaling.\n"
         "- **cli s**: wall time of the command-line tool as a process, `pcl_l1_skeleton SCAN "
         "OUT.ply --quiet --threads T --seed S`, from fork to exit: start-up, reading the scan (a "
         "synthetic one from the binary PCD it was written to first, a real one from its own "
         "file), the method, writing the skeleton. Median of the runs; every run is checked to "
         "write the graph that compute returned (a row where it does not is listed under the "
         "table). – when the tool is not timed (--no-cli).\n"
         "- **core s**: wall time of `pcl::l1skeleton::GridSearch` construction plus "
         "`pcl::l1skeleton::skeletonize` on the same points already shifted (median). The phase "
         "columns are the medians of `SkeletonizerResult::times` of these runs; **other** is "
         "`times.total` minus the five phases (sampling, node types, the point-to-node map).\n"
         "- **cpu s**: user + system CPU time of the compute run's process (median), from "
         "`wait4`; cpu / compute near the thread count means the parallel loops keep the cores "
         "busy. On a shared machine CPU time is less noisy than wall time.\n"
         "- **stages**, **iterations**, **samples**: neighbourhood sizes used, contraction "
         "iterations over all stages, samples drawn.\n"
         "- **peak MiB**: the `ru_maxrss` (peak resident set size, from `wait4`) of the child "
         "process that ran compute, minus the `ru_maxrss` of an idle child forked from the same "
         "parent just before, which exits at once. Both children inherit the parent's memory: "
         "the input `pcl::PointCloud`, the shifted double-precision copy of its points that the "
         "core path reads, and the parent's heap. So peak MiB is what a run allocates on top of "
         "its input (for compute, its own double-precision copy included); the maximum over the "
         "runs. **bytes/point** is it divided by the number of points. **core MiB** is the same "
         "for the core path. Fixed costs (thread stacks, allocator arenas: a few MiB) dominate "
         "the small cases, so bytes/point means most at the large sizes.\n"
         "- **coverage**, **precision**, **centring**, **length**, **components**, **loops**, "
         "**junctions**, **ends**, **pass**: `pcl::l1skeleton::evaluation::evaluate` of the "
         "compute path's skeleton against `synthetic::toCurveSkeleton(centerline)` with the "
         "default options (tolerance = the local tube radius); centring is the median distance "
         "to the true centerline over the local radius; length is the skeleton's length over "
         "the truth's; components, loops, junctions and ends as found/true; pass is "
         "`evaluation::passes` (coverage and precision at least 0.9, one component, the true "
         "number of loops). Spurs and detours inside the tube pass that rule, and show in "
         "centring, length, junctions and ends. Real scans have no truth, so no quality "
         "columns.\n"
         "- Both paths are checked to return the same graph in every run; a row where they do "
         "not is listed under the table.\n"
         "- A run that exceeds the timeout is killed; the row says so, and the larger sizes of "
         "that shape are skipped.\n";
}

bool
makeSyntheticInput(synthetic::Shape shape,
                   std::size_t n,
                   const Options& o,
                   Input& input,
                   std::string& error)
{
  synthetic::Degradation degradation;
  synthetic::degradationPreset(o.degradation, degradation);
  const synthetic::Centerline centerline = synthetic::makeShape(shape, o.seed);
  const l1::Points scan = synthetic::makeScan(centerline, n, degradation, o.seed);
  if (scan.size() != n) {
    error = "makeScan gave " + std::to_string(scan.size()) + " points for " +
            synthetic::shapeName(shape) + " at " + std::to_string(n);
    return false;
  }
  input = Input{};
  input.name = synthetic::shapeName(shape);
  input.cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  input.cloud->reserve(n);
  for (const auto& p : scan)
    input.cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                         static_cast<float>(p.z())));
  prepareCoreInput(input);
  input.truth = synthetic::toCurveSkeleton(centerline);
  return true;
}

} // namespace

int
main(int argc, char** argv)
{
  Options o;
  bool help = false;
  const std::string bad = parseOptions(argc, argv, o, help);
  if (help) {
    printUsage(std::cout);
    return EXIT_SUCCESS;
  }
  if (!bad.empty())
    return fail(kExitBadOption, bad);

  l1::Parameters params;
  params.threads = o.threads;
  params.seed = o.seed;
  const std::string invalid = params.validate();
  if (!invalid.empty())
    return fail(kExitBadOption, invalid);

  // The synthetic scans go to a file there for the command-line tool; so does its output.
  fs::path scratch;
  if (!o.cli.empty()) {
    std::error_code ec;
    std::string pattern = (fs::temp_directory_path(ec) / "pcl_l1_skeleton_bench.XXXXXX").string();
    if (ec || ::mkdtemp(&pattern[0]) == nullptr)
      return fail(kExitFailure, "cannot make a scratch folder for the command-line tool's runs");
    scratch = pattern;
  }
  struct RemoveScratch
  {
    const fs::path& folder;
    ~RemoveScratch()
    {
      std::error_code ec;
      if (!folder.empty())
        fs::remove_all(folder, ec);
    }
  } remove_scratch{scratch};

  const std::string load_start = loadAverage();
  std::ostream& out = std::cout;
  out << "# Benchmark of the L1-medial skeleton\n"
         "\n"
         "Produced by `"
      << commandLine(argc, argv)
      << "` (its standard output is this document; run it from the build folder).\n"
         "\n"
         "- machine: "
      << cpuModel() << ", " << std::thread::hardware_concurrency()
      << " hardware threads; 1-minute load average " << load_start
      << " at the start\n"
         "- method: default parameters, threads "
      << o.threads << (o.threads == 0 ? " (all cores)" : "") << ", seed " << o.seed
      << "\n"
         "- synthetic scans: `synthetic::makeScan(makeShape(shape, "
      << o.seed << "), points, degradation \"" << o.degradation << "\", " << o.seed
      << ")`\n"
         "- up to "
      << o.repeat << " run(s) of each path per case (column runs), each in its own process";
  if (!o.cli.empty())
    out << "; command-line tool `" << fs::path(o.cli).filename().string() << "` timed too";
  if (o.budget > 0.0)
    out << "; no new repeat once a case has used " << format("%g", o.budget) << " s";
  out << "; timeout " << format("%g", o.timeout) << " s per run\n\n";

  out << "## Synthetic scans\n\n" << kSyntheticHeader << "\n" << kSyntheticRule << "\n";
  std::vector<std::string> notes;
  // µs per point of the compute path, by shape and size, for the scaling ratio.
  std::map<std::string, std::map<std::size_t, double>> per_point;
  // The same for the command-line tool, when it is timed.
  std::map<std::string, std::map<std::size_t, double>> cli_per_point;
  std::map<std::string, std::string> missing;
  for (const synthetic::Shape shape : o.shapes) {
    const std::string name = synthetic::shapeName(shape);
    std::string skip_reason;
    for (const std::size_t n : o.sizes) {
      if (!skip_reason.empty()) {
        out << failureRow(name, n, skip_reason, kSyntheticColumns) << "\n";
        missing[name + std::to_string(n)] = skip_reason;
        continue;
      }
      Input input;
      std::string error;
      std::cerr << "pcl_l1_skeleton_bench: " << name << " " << n << " points\n";
      if (!makeSyntheticInput(shape, n, o, input, error))
        return fail(kExitFailure, error);
      if (!o.cli.empty()) {
        input.file = (scratch / "scan.pcd").string();
        if (!l1::io::writePointCloud(input.file, *input.cloud, error))
          return fail(kExitFailure, error);
      }
      const CaseResult c = runCase(input, o, params, scratch);
      if (!c.failure.empty()) {
        out << failureRow(name, n, c.failure, kSyntheticColumns) << "\n" << std::flush;
        missing[name + std::to_string(n)] = c.failure;
        if (c.timed_out)
          skip_reason = "skipped: " + std::to_string(n) + " timed out";
        continue;
      }
      const evaluation::SkeletonMetrics m =
          evaluation::evaluate(c.skeleton, *input.truth, evaluation::MetricsOptions{});
      std::string why;
      const bool pass = evaluation::passes(m, &why);
      std::vector<std::string> cells{name, std::to_string(n)};
      for (const std::string& cell : timingCells(c))
        cells.push_back(cell);
      cells.insert(cells.end(),
                   {evaluation::fixedDecimals(m.coverage, 3),
                    evaluation::fixedDecimals(m.precision, 3),
                    evaluation::fixedDecimals(m.centring_median, 3),
                    evaluation::fixedDecimals(
                        m.truth_length > 0.0 ? m.skeleton_length / m.truth_length : 0.0, 2),
                    evaluation::gotOfTrue(m.components, m.truth_components),
                    evaluation::gotOfTrue(m.loops, m.truth_loops),
                    evaluation::gotOfTrue(m.junctions, m.truth_junctions),
                    evaluation::gotOfTrue(m.ends, m.truth_ends),
                    pass ? "yes" : "no"});
      out << row(cells) << "\n" << std::flush;
      per_point[name][n] = 1e6 * c.compute_wall / static_cast<double>(n);
      if (!std::isnan(c.cli_wall))
        cli_per_point[name][n] = 1e6 * c.cli_wall / static_cast<double>(n);
      if (!pass)
        notes.push_back(name + " " + std::to_string(n) + ": fails: " + why);
      if (!c.same_skeleton)
        notes.push_back(name + " " + std::to_string(n) +
                        ": the core and compute paths (or two runs) returned different graphs");
      if (!c.cli_same)
        notes.push_back(name + " " + std::to_string(n) +
                        ": the command-line tool wrote another graph than compute");
    }
  }
  out << "\n";
  for (const synthetic::Shape shape : o.shapes) {
    const std::string name = synthetic::shapeName(shape);
    const bool has_small = std::find(o.sizes.begin(), o.sizes.end(), 100000) != o.sizes.end();
    const bool has_large = std::find(o.sizes.begin(), o.sizes.end(), 1000000) != o.sizes.end();
    if (!has_small || !has_large)
      continue;
    const auto& pp = per_point[name];
    const auto& cp = cli_per_point[name];
    if (pp.count(100000) && pp.count(1000000))
      out << "- " << name << ": time per point at 1M / at 100K = "
          << format("%.2f", pp.at(1000000) / pp.at(100000))
          << (cp.count(100000) && cp.count(1000000)
                  ? "; command-line tool " + format("%.2f", cp.at(1000000) / cp.at(100000))
                  : std::string())
          << " (1.00 is linear scaling)\n";
    else
      out << "- " << name << ": time per point at 1M / at 100K: not measured ("
          << (pp.count(100000) ? "1M " + missing[name + "1000000"]
                               : "100K " + missing[name + "100000"])
          << ")\n";
  }
  for (const std::string& note : notes)
    out << "- " << note << "\n";
  out << "\n";

  if (o.use_data) {
    out << "## Real scans\n\n";
    std::error_code ec;
    if (!fs::is_directory(o.data, ec)) {
      out << "Skipped: no folder " << o.data << ".\n\n";
    }
    else {
      out << "The files of `" << o.data
          << "`, read with `pcl::l1skeleton::io::readPointCloud`; points are the finite ones.\n\n";
      out << "| scan | points | runs | compute s | cli s | core s | cpu s | µs/point | density s | "
             "contraction s | branches s | graph s | recentering s | other s | stages | iterations | "
             "samples | peak MiB | bytes/point | core MiB |\n"
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:"
             "|---:|---:|---:|\n";
      std::vector<std::string> real_notes;
      for (const fs::path& file : realScans(o.data)) {
        Input input;
        input.name = file.filename().string();
        input.cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
        std::string error;
        if (!l1::io::readPointCloud(file.string(), *input.cloud, error))
          return fail(kExitFailure, error);
        prepareCoreInput(input);
        input.file = file.string();
        std::cerr << "pcl_l1_skeleton_bench: " << input.name << "\n";
        const CaseResult c = runCase(input, o, params, scratch);
        if (!c.failure.empty()) {
          out << failureRow(input.name, c.points, c.failure, 20) << "\n" << std::flush;
          continue;
        }
        std::vector<std::string> cells{input.name, std::to_string(c.points)};
        for (const std::string& cell : timingCells(c))
          cells.push_back(cell);
        out << row(cells) << "\n" << std::flush;
        if (!c.same_skeleton)
          real_notes.push_back(input.name +
                               ": the core and compute paths (or two runs) returned different graphs");
        if (!c.cli_same)
          real_notes.push_back(input.name + ": the command-line tool wrote another graph than compute");
      }
      out << "\n";
      for (const std::string& note : real_notes)
        out << "- " << note << "\n";
      if (!real_notes.empty())
        out << "\n";
    }
  }
  out << "1-minute load average at the end: " << loadAverage() << ".\n\n";
  printLegend(out);
  out.flush();
  if (!out)
    return fail(kExitFailure, "cannot write the output");
  return EXIT_SUCCESS;
}
