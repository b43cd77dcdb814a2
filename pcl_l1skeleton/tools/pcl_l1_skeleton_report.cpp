/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * pcl_l1_skeleton_report: the quality report. Every synthetic shape under every degradation
 * preset, skeletonized with the library's defaults and scored against its true centerline,
 * and the real scans of a data folder, each run in its own child process for its time and
 * peak memory, written as one Markdown file with a picture per case.
 */
#include <pcl_l1skeleton/evaluation/report_child.h>
#include <pcl_l1skeleton/evaluation/report_table.h>
#include <pcl_l1skeleton/evaluation/skeleton_metrics.h>
#include <pcl_l1skeleton/evaluation/truth_observability.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/io/atomic_file.h>
#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/skeleton_io.h>
#include <pcl_l1skeleton/io/text_utils.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>
#include <pcl_l1skeleton/synthetic/degradation.h>
#include <pcl_l1skeleton/synthetic/scan.h>
#include <pcl_l1skeleton/synthetic/shapes.h>
#include <pcl_l1skeleton/synthetic/to_curve_skeleton.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
namespace evaluation = pcl::l1skeleton::evaluation;
namespace synthetic = pcl::l1skeleton::synthetic;
namespace l1io = pcl::l1skeleton::io;

namespace
{
constexpr int kExitBadFile = 1;
constexpr int kExitBadOption = 2;
/** \brief Pictures are small so that the committed report stays light. */
constexpr const char* kPictureSize = "480x360";

std::string
joined(const std::vector<std::string>& names, const std::string& separator)
{
  std::string s;
  for (const std::string& name : names)
    s += (s.empty() ? "" : separator) + name;
  return s;
}

std::vector<std::string>
allShapeNames()
{
  std::vector<std::string> names;
  for (const synthetic::Shape shape : synthetic::allShapes())
    names.push_back(synthetic::shapeName(shape));
  return names;
}

void
printUsage(std::ostream& out)
{
  out << "Usage: pcl_l1_skeleton_report [options]\n"
         "\n"
         "Skeletonize every synthetic shape under every degradation preset with the library's\n"
         "defaults, score each against its true centerline, skeletonize the real scans of the\n"
         "data folder, and write DIR/report.md with one picture per case in DIR/pictures.\n"
         "\n"
         "Options:\n"
         "  --points N           points per synthetic scan (default 20000)\n"
         "  --out DIR            output folder (default docs/report)\n"
         "  --shapes A,B         shapes (default all: "
      << joined(allShapeNames(), ",")
      << ")\n"
         "  --degradations A,B   presets (default all: "
      << joined(synthetic::degradationPresetNames(), ",")
      << ")\n"
         "  --data DIR           real scans (.ply .pcd .xyz .txt .csv; default ../shared/data),\n"
         "                       skipped when the folder does not exist\n"
         "  --seed S             seed of the synthetic scans (default 0)\n"
         "  --method-seed M      seed of the method's random samples (setSeed; default: the\n"
         "                       library's, 0): another draw of the same scans, to tell a\n"
         "                       change of the method from the spread of its draw\n"
         "  --no-pictures        write no picture\n"
         "  --viewer PATH        pcl_l1_skeleton_view (default: next to this program)\n"
         "  --commit TEXT        the commit to name in the report (default: git rev-parse)\n"
         "  --help               show this help\n"
         "\n"
         "Pictures are rendered by pcl_l1_skeleton_view --screenshot on $DISPLAY when set,\n"
         "else under xvfb-run -a; without either they are skipped, and the report says so.\n"
         "\n"
         "Exit status: 0 when the report is written (whatever the cases scored), 1 when it\n"
         "cannot be written, 2 for bad options.\n";
}

int
fail(int status, const std::string& message)
{
  std::cerr << "pcl_l1_skeleton_report: " << message << "\n";
  if (status == kExitBadOption)
    std::cerr << "Run pcl_l1_skeleton_report --help for the usage.\n";
  return status;
}

/** \brief The comma-separated items, empty ones included ("a," gives "a" and ""). */
std::vector<std::string>
splitList(const std::string& text)
{
  std::vector<std::string> items(1);
  for (const char c : text)
    if (c == ',')
      items.emplace_back();
    else
      items.back() += c;
  return items;
}

/** \brief Quote for the POSIX shell, also used to show the command line. */
std::string
shellQuoted(const std::string& text)
{
  if (!text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-./=,:+") == std::string::npos)
    return text;
  std::string quoted = "'";
  for (const char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

struct Options
{
  std::uint64_t points = 20000, seed = 0;
  std::optional<std::uint64_t> method_seed; // unset: the library's default, no setter called
  std::string out = "docs/report", data = "../shared/data", viewer, commit;
  std::vector<std::string> shapes = allShapeNames();
  std::vector<std::string> degradations = synthetic::degradationPresetNames();
  bool pictures = true;
};

/** \brief Parse the command line; returns -1 to go on, else the exit status. */
int
parseOptions(int argc, char** argv, Options& options)
{
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      printUsage(std::cout);
      return EXIT_SUCCESS;
    }
    if (arg == "--no-pictures") {
      options.pictures = false;
      continue;
    }
    const std::vector<std::string> valued{"--points", "--out", "--shapes", "--degradations",
                                          "--data", "--seed", "--method-seed", "--viewer",
                                          "--commit"};
    if (std::find(valued.begin(), valued.end(), arg) == valued.end())
      return fail(kExitBadOption, (arg.size() > 1 && arg[0] == '-' ? "unknown option " : "unexpected argument ") + arg);
    if (i + 1 >= argc)
      return fail(kExitBadOption, "option " + arg + " needs a value");
    const std::string value = argv[++i];
    const auto bad = [&](const std::string& expected) {
      return fail(kExitBadOption, "invalid value '" + value + "' for " + arg + " (expected " + expected + ")");
    };
    if (arg == "--points") {
      if (!l1io::parseUnsigned(value, options.points) || options.points < 100 || options.points > 10000000)
        return bad("an integer from 100 to 10000000");
    }
    else if (arg == "--seed") {
      if (!l1io::parseUnsigned(value, options.seed))
        return bad("a non-negative integer");
    }
    else if (arg == "--method-seed") {
      std::uint64_t method_seed = 0;
      if (!l1io::parseUnsigned(value, method_seed))
        return bad("a non-negative integer");
      options.method_seed = method_seed;
    }
    else if (arg == "--shapes" || arg == "--degradations") {
      const bool shapes = arg == "--shapes";
      const std::vector<std::string> known =
          shapes ? allShapeNames() : synthetic::degradationPresetNames();
      const std::vector<std::string> items = splitList(value);
      for (const std::string& item : items)
        if (std::find(known.begin(), known.end(), item) == known.end())
          return bad("a comma-separated list of " + joined(known, ",") + "; '" + item + "' is none");
      (shapes ? options.shapes : options.degradations) = items;
    }
    else if (value.empty())
      return bad("a non-empty value");
    else if (arg == "--out")
      options.out = value;
    else if (arg == "--data")
      options.data = value;
    else if (arg == "--viewer")
      options.viewer = value;
    else
      options.commit = value;
  }
  return -1;
}

// --- what runs in the child process: text of "key value" lines ---------------------------

std::string
number(double value)
{
  char text[40];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

std::map<std::string, std::string>
parseFields(const std::string& text)
{
  std::map<std::string, std::string> fields;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t space = line.find(' ');
    if (space != std::string::npos)
      fields[line.substr(0, space)] = line.substr(space + 1);
  }
  return fields;
}

double
field(const std::map<std::string, std::string>& fields, const std::string& key)
{
  const auto it = fields.find(key);
  return it == fields.end() ? std::nan("") : std::strtod(it->second.c_str(), nullptr);
}

/** \brief A count sent by the child; -1 when it is missing (never cast a NaN to an int). */
long long
countField(const std::map<std::string, std::string>& fields, const std::string& key)
{
  const double value = field(fields, key);
  return std::isfinite(value) && std::abs(value) < 1e15 ? static_cast<long long>(value) : -1;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr
toCloud(const pcl::l1skeleton::Points& points)
{
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const Eigen::Vector3d& p : points)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
  return cloud;
}

/** \brief The library with every default: no setter is called, so no case is tuned. Only
 *  the seed of the random samples may be given (--method-seed), the same for every case. */
bool
skeletonize(const Options& options,
            const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
            pcl::CurveSkeleton& skeleton,
            double& seconds)
{
  pcl::L1MedialSkeleton<pcl::PointXYZ> method;
  method.setInputCloud(cloud);
  if (options.method_seed)
    method.setSeed(*options.method_seed);
  const auto start = std::chrono::steady_clock::now();
  const bool ok = method.compute(skeleton);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return ok;
}

/** \brief Writes the skeleton for the viewer when path is not empty; a failure costs the
 *  picture only, so it is noted in the text instead of failing the case. */
void
writeSkeletonForPicture(const std::string& path, const pcl::CurveSkeleton& skeleton, std::string& out)
{
  std::string error;
  if (!path.empty() && !l1io::writeSkeleton(path, skeleton, error))
    out += "picture_error " + error + "\n";
}

/** \brief First step of a synthetic case, in a child of its own: the scan, written as a
 *  binary PLY of floats (which reads back bit for bit). Making a scan with missing views
 *  draws many more candidate points than it keeps; done apart, that memory counts in neither
 *  the tool nor the measured step. */
bool
makeScanWork(const Options& options,
             const std::string& shape_name,
             const std::string& degradation_name,
             const std::string& cloud_path,
             std::string& out)
{
  synthetic::Shape shape;
  synthetic::Degradation degradation;
  if (!synthetic::shapeFromName(shape_name, shape) ||
      !synthetic::degradationPreset(degradation_name, degradation)) {
    out = "unknown shape or degradation";
    return false;
  }
  const pcl::l1skeleton::Points points = synthetic::makeScan(
      synthetic::makeShape(shape, options.seed), static_cast<std::size_t>(options.points),
      degradation, options.seed);
  if (points.size() != options.points) {
    out = "could not make the scan";
    return false;
  }
  return l1io::writePointCloud(cloud_path, *toCloud(points), out);
}

/** \brief The measured step of a synthetic case: read the scan, skeletonize, score against
 *  the true centerline. */
bool
syntheticWork(const Options& options,
              const std::string& shape_name,
              const std::string& cloud_path,
              const std::string& skeleton_path,
              std::string& out)
{
  synthetic::Shape shape;
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (!synthetic::shapeFromName(shape_name, shape) || !l1io::readPointCloud(cloud_path, *cloud, out))
    return false;
  pcl::CurveSkeleton skeleton;
  double seconds = 0.0;
  if (!skeletonize(options, cloud, skeleton, seconds)) {
    out = "compute() failed";
    return false;
  }
  const pcl::CurveSkeleton truth =
      synthetic::toCurveSkeleton(synthetic::makeShape(shape, options.seed));
  const evaluation::SkeletonMetrics m =
      evaluation::evaluate(skeleton, truth, evaluation::MetricsOptions());
  out = "seconds " + number(seconds) + "\ncoverage " + number(m.coverage) + "\nunseen " +
        number(evaluation::unseenFraction(truth, *cloud)) + "\nprecision " +
        number(m.precision) + "\ncentring_median " + number(m.centring_median) +
        "\ncentring_p95 " + number(m.centring_p95) + "\ncomponents " + number(m.components) +
        "\nloops " + number(m.loops) + "\njunctions " + number(m.junctions) + "\nends " +
        number(m.ends) + "\ntruth_components " + number(m.truth_components) +
        "\ntruth_loops " + number(m.truth_loops) + "\ntruth_junctions " +
        number(m.truth_junctions) + "\ntruth_ends " + number(m.truth_ends) +
        "\nskeleton_length " + number(m.skeleton_length) + "\ntruth_length " +
        number(m.truth_length) + "\n";
  writeSkeletonForPicture(skeleton_path, skeleton, out);
  return true;
}

evaluation::SkeletonMetrics
metricsFrom(const std::map<std::string, std::string>& f)
{
  evaluation::SkeletonMetrics m;
  const auto count = [&f](const char* key) { return static_cast<int>(countField(f, key)); };
  m.coverage = field(f, "coverage");
  m.precision = field(f, "precision");
  m.centring_median = field(f, "centring_median");
  m.centring_p95 = field(f, "centring_p95");
  m.components = count("components");
  m.loops = count("loops");
  m.junctions = count("junctions");
  m.ends = count("ends");
  m.truth_components = count("truth_components");
  m.truth_loops = count("truth_loops");
  m.truth_junctions = count("truth_junctions");
  m.truth_ends = count("truth_ends");
  m.skeleton_length = field(f, "skeleton_length");
  m.truth_length = field(f, "truth_length");
  return m;
}

bool
scanWork(const Options& options,
         const std::string& path,
         const std::string& skeleton_path,
         std::string& out)
{
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::string error;
  if (!l1io::readPointCloud(path, *cloud, error)) {
    out = error;
    return false;
  }
  pcl::CurveSkeleton skeleton;
  double seconds = 0.0;
  if (!skeletonize(options, cloud, skeleton, seconds)) {
    out = "compute() failed";
    return false;
  }
  pcl::l1skeleton::Graph graph;
  for (const pcl::PointXYZ& p : skeleton.nodes)
    graph.nodes.emplace_back(p.x, p.y, p.z);
  for (const pcl::Vertices& e : skeleton.edges)
    graph.edges.push_back({static_cast<int>(e.vertices[0]), static_cast<int>(e.vertices[1])});
  std::vector<int> component;
  const std::vector<int> degree = pcl::l1skeleton::nodeDegrees(graph);
  out = "seconds " + number(seconds) + "\npoints " + std::to_string(cloud->size()) + "\nnodes " +
        std::to_string(graph.nodes.size()) + "\nedges " + std::to_string(graph.edges.size()) +
        "\nbranches " + std::to_string(skeleton.num_branches) + "\njunctions " +
        std::to_string(std::count_if(degree.begin(), degree.end(), [](int d) { return d >= 3; })) +
        "\nends " + std::to_string(std::count(degree.begin(), degree.end(), 1)) + "\nloops " +
        std::to_string(pcl::l1skeleton::independentLoops(graph)) + "\ncomponents " +
        std::to_string(pcl::l1skeleton::connectedComponents(graph, component)) + "\n";
  writeSkeletonForPicture(skeleton_path, skeleton, out);
  return true;
}

// --- pictures ------------------------------------------------------------------------------

struct Pictures
{
  bool enabled = false;
  std::string viewer;  //!< the viewer, quoted for the shell
  std::string prefix;  //!< "xvfb-run -a ... " or empty
  std::string note;    //!< why there are none, or how they were made
  int failures = 0;
};

bool
onPath(const std::string& program)
{
  const char* path = std::getenv("PATH");
  std::stringstream in(path ? path : "");
  std::string folder;
  while (std::getline(in, folder, ':'))
    if (!folder.empty() && ::access((fs::path(folder) / program).c_str(), X_OK) == 0)
      return true;
  return false;
}

Pictures
setUpPictures(const Options& options)
{
  Pictures pictures;
  if (!options.pictures) {
    pictures.note = "Pictures: none (--no-pictures).";
    return pictures;
  }
  std::string viewer = options.viewer;
  if (viewer.empty()) {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    viewer = ((ec ? fs::path() : self.parent_path()) / "pcl_l1_skeleton_view").string();
  }
  if (::access(viewer.c_str(), X_OK) != 0) {
    pictures.note = "Pictures: none (no viewer at " + viewer + "; build pcl_l1_skeleton_view).";
    return pictures;
  }
  const char* display = std::getenv("DISPLAY");
  if (display && *display)
    pictures.note = "Pictures: pcl_l1_skeleton_view --screenshot on the display " + std::string(display) + ".";
  else if (onPath("xvfb-run")) {
    // A 24-bit screen: xvfb-run's default depth may offer no OpenGL visual.
    pictures.prefix = "xvfb-run -a -s '-screen 0 1024x768x24' ";
    pictures.note = "Pictures: pcl_l1_skeleton_view --screenshot under xvfb-run.";
  }
  else {
    pictures.note = "Pictures: none (no DISPLAY and no xvfb-run; install xvfb).";
    return pictures;
  }
  pictures.enabled = true;
  pictures.viewer = shellQuoted(viewer);
  return pictures;
}

/** \brief The picture of one case; returns its path relative to the report, or "" (and
 *  counts the failure) when the viewer failed. */
std::string
renderPicture(Pictures& pictures,
              const fs::path& out_dir,
              const std::string& name,
              const std::string& cloud,
              const std::string& skeleton,
              const fs::path& log)
{
  const std::string relative = "pictures/" + name + ".png";
  const std::string command = pictures.prefix + pictures.viewer + " " + shellQuoted(cloud) +
                              " " + shellQuoted(skeleton) + " --size " + kPictureSize +
                              " --screenshot " + shellQuoted((out_dir / relative).string()) +
                              " >" + shellQuoted(log.string()) + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    ++pictures.failures;
    std::cerr << "pcl_l1_skeleton_report: the picture " << relative << " failed (" << log.string() << ")\n";
    return "";
  }
  return relative;
}

// --- provenance ----------------------------------------------------------------------------

/** \brief The first line a shell command prints, "" when it fails. */
std::string
firstLineOf(const std::string& command)
{
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe)
    return "";
  char buffer[4096];
  std::string line;
  if (std::fgets(buffer, sizeof(buffer), pipe))
    line = buffer;
  const int status = ::pclose(pipe);
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r'))
    line.pop_back();
  return status == 0 ? line : "";
}

/** \brief The short commit of the working directory, "-dirty" when tracked files other than
 *  the report's own differ from it; "unknown" outside a git work tree. */
std::string
gitCommit(const fs::path& out_dir)
{
  const std::string commit = firstLineOf("git rev-parse --short HEAD");
  if (commit.empty())
    return "unknown";
  const std::string top = firstLineOf("git rev-parse --show-toplevel");
  std::error_code ec;
  const fs::path report = fs::relative(fs::weakly_canonical(out_dir, ec), fs::path(top), ec);
  std::string exclude;
  if (!ec && !report.empty() && report.native().compare(0, 2, "..") != 0)
    exclude = " -- " + shellQuoted(top) + " " + shellQuoted(":(exclude)" + (fs::path(top) / report).string());
  const std::string changed = firstLineOf("git status --porcelain --untracked-files=no" + exclude);
  return changed.empty() ? commit : commit + "-dirty";
}

std::string
utcNow()
{
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

std::string
commandLine(int argc, char** argv)
{
  std::vector<std::string> words;
  for (int i = 0; i < argc; ++i)
    words.push_back(shellQuoted(argv[i]));
  return joined(words, " ");
}

std::vector<fs::path>
scanFiles(const std::string& folder)
{
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string ext = l1io::extensionOf(entry.path().string());
    if (entry.is_regular_file(ec) &&
        (ext == ".ply" || ext == ".pcd" || ext == ".xyz" || ext == ".txt" || ext == ".csv"))
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string
oneDecimal(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", value);
  return text;
}
} // namespace

int
main(int argc, char** argv)
{
  Options options;
  const int parsed = parseOptions(argc, argv, options);
  if (parsed >= 0)
    return parsed;

  const fs::path out_dir = options.out;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir))
    return fail(kExitBadFile, "cannot create the output folder " + options.out);
  // Read before the cases run, which takes minutes: the commit and date of the code that ran.
  const std::string commit = options.commit.empty() ? gitCommit(out_dir) : options.commit;
  const std::string date = utcNow();
  Pictures pictures = setUpPictures(options);
  if (pictures.enabled) {
    // Pictures of cases no longer in the report would be left behind otherwise.
    fs::create_directories(out_dir / "pictures", ec);
    for (const auto& entry : fs::directory_iterator(out_dir / "pictures", ec))
      if (entry.path().extension() == ".png")
        fs::remove(entry.path(), ec);
  }
  // The scans and the skeletons, passed from child to child and to the viewer.
  std::string pattern = (fs::temp_directory_path(ec) / "pcl_l1_skeleton_report.XXXXXX").string();
  if (!::mkdtemp(&pattern[0]))
    return fail(kExitBadFile, "cannot create a temporary folder " + pattern);
  const fs::path work = pattern;

  // What a child process costs before any work: the program and its libraries.
  evaluation::ChildRun baseline;
  std::string error;
  evaluation::runInChild([](std::string&) { return true; }, baseline, error);

  std::vector<evaluation::SyntheticCase> cases;
  const std::size_t total = options.shapes.size() * options.degradations.size();
  for (const std::string& shape : options.shapes)
    for (const std::string& degradation : options.degradations) {
      evaluation::SyntheticCase c;
      c.shape = shape;
      c.degradation = degradation;
      const std::string cloud = (work / "cloud.ply").string();
      const std::string skeleton = pictures.enabled ? (work / "skeleton.ply").string() : "";
      // A failed case must not be pictured with the files of the case before it.
      fs::remove(cloud, ec);
      fs::remove(skeleton, ec);
      evaluation::ChildRun run;
      c.ran = evaluation::runInChild(
                  [&](std::string& out) { return makeScanWork(options, shape, degradation, cloud, out); },
                  run, c.error) &&
              evaluation::runInChild(
                  [&](std::string& out) { return syntheticWork(options, shape, cloud, skeleton, out); },
                  run, c.error);
      c.peak_mib = run.peak_rss_mib; // of the step that failed, when one did
      if (c.ran) {
        const auto fields = parseFields(run.output);
        c.metrics = metricsFrom(fields);
        c.unseen = field(fields, "unseen");
        c.seconds = field(fields, "seconds");
        if (pictures.enabled && fs::exists(skeleton))
          c.picture = renderPicture(pictures, out_dir, shape + "_" + degradation, cloud, skeleton,
                                    work / "viewer.log");
      }
      std::string why;
      const bool pass = evaluation::casePasses(c, &why);
      std::cout << "[" << cases.size() + 1 << "/" << total << "] " << shape << " " << degradation
                << ": " << (pass ? "pass" : "FAIL: " + why) << " (" << oneDecimal(c.seconds)
                << " s, " << oneDecimal(c.peak_mib) << " MiB)" << std::endl;
      cases.push_back(c);
    }

  std::vector<evaluation::ScanCase> scans;
  const bool has_data = fs::is_directory(options.data);
  if (has_data)
    for (const fs::path& path : scanFiles(options.data)) {
      evaluation::ScanCase s;
      s.name = path.filename().string();
      const std::string skeleton = pictures.enabled ? (work / "skeleton.ply").string() : "";
      fs::remove(skeleton, ec);
      evaluation::ChildRun run;
      s.ran = evaluation::runInChild(
          [&](std::string& out) { return scanWork(options, path.string(), skeleton, out); }, run, s.error);
      s.peak_mib = run.peak_rss_mib;
      const auto f = parseFields(run.output);
      if (s.ran) {
        const auto count = [&f](const char* key) { return static_cast<int>(countField(f, key)); };
        s.seconds = field(f, "seconds");
        s.points = countField(f, "points");
        s.nodes = count("nodes");
        s.edges = count("edges");
        s.branches = count("branches");
        s.junctions = count("junctions");
        s.ends = count("ends");
        s.loops = count("loops");
        s.components = count("components");
        if (pictures.enabled && fs::exists(skeleton))
          s.picture = renderPicture(pictures, out_dir, "scan_" + path.stem().string(),
                                    path.string(), skeleton, work / "viewer.log");
      }
      std::cout << "[scan] " << s.name << ": "
                << (s.ran ? std::to_string(s.nodes) + " nodes" : "FAIL: " + s.error) << " ("
                << oneDecimal(s.seconds) << " s, " << oneDecimal(s.peak_mib) << " MiB)" << std::endl;
      scans.push_back(s);
    }
  fs::remove_all(work, ec);

  std::ostringstream md;
  md << "# Skeleton quality report\n\n"
        "Written by `pcl_l1_skeleton_report`; regenerate it with the command at the end, "
        "never edit it by hand.\n\n"
     << evaluation::summaryLine(evaluation::summarize(cases)) << "\n\n"
     << "## Synthetic scans\n\n"
     << options.points << " points per scan, seed " << options.seed
     << (options.method_seed ? ", method seed " + std::to_string(*options.method_seed) : "")
     << ", the library's defaults for every case. A case passes when its skeleton has one "
        "component (when the truth has one), as many loops as the truth, coverage of at least "
     << evaluation::kPassMinCoverage << " and precision of at least " << evaluation::kPassMinPrecision
     << " (within the local tube radius of the truth). Unseen is the fraction of the true "
        "centerline with fewer than 3 scan points within 1.5 local radii: what the scan did not "
        "see, which no skeleton made from the data covers (coverage is at most about 1 minus "
        "it). Centring is the distance to the true centerline over the local radius. Counts "
        "read got/true.\n\n"
     << evaluation::syntheticTableHeader();
  for (const auto& c : cases)
    md << evaluation::syntheticTableRow(c);
  std::string failures;
  for (const auto& c : cases) {
    std::string why;
    if (!evaluation::casePasses(c, &why))
      failures +=
          "- " + c.shape + " / " + c.degradation + ": " + why + evaluation::unseenNote(c) + "\n";
  }
  if (!failures.empty())
    md << "\nWhy the failed cases failed:\n\n" << failures;

  md << "\n## Real scans\n\n";
  if (!has_data)
    md << "Skipped: no folder " << options.data << ".\n";
  else if (scans.empty())
    md << "Skipped: no point cloud in " << options.data << ".\n";
  else {
    md << "The files of " << options.data
       << ", with the library's defaults. There is no ground truth: the table tells what the "
          "skeleton is, the pictures whether it is right.\n\n"
       << evaluation::scanTableHeader();
    for (const auto& s : scans)
      md << evaluation::scanTableRow(s);
    for (const auto& s : scans)
      if (!s.ran)
        md << "\n- " << s.name << ": " << s.error;
    md << "\n";
  }

  md << "\n## How this report was made\n\n"
     << "- Command: `" << commandLine(argc, argv) << "`\n"
     << "- Date: " << date << "\n"
     << "- Commit: " << commit << "\n"
     << "- Machine: " << std::thread::hardware_concurrency()
     << " hardware threads; the library uses them all (its default).\n"
     << "- Time: wall time of `compute()` alone (not the scan, the scoring or the picture).\n"
     << "- Memory: peak resident set size (ru_maxrss from wait4) of a child process forked "
        "for the case, which read the scan (made before by another child), skeletonized and "
        "scored it. It includes what the child shares with the tool at the fork: a child "
        "that does nothing peaks at "
     << oneDecimal(baseline.peak_rss_mib) << " MiB.\n"
     << "- " << pictures.note
     << (pictures.failures > 0 ? " " + std::to_string(pictures.failures) + " of them failed." : "")
     << "\n";

  const std::string report = (out_dir / "report.md").string();
  const std::string text = md.str();
  if (!l1io::writeStreamAtomically(
          report, [&text](std::ostream& out, std::string&) { return bool(out << text); }, error))
    return fail(kExitBadFile, error);
  std::cout << "pcl_l1_skeleton_report: wrote " << report << "\n";
  return EXIT_SUCCESS;
}
