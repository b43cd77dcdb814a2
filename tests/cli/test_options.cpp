/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * pcl_l1_skeleton options: --help and --version, progress lines, and every algorithm option
 * reaching the algorithm.
 */
#include "cli/cli_test_utils.h"

#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/parameters.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>

using namespace cli_test;
using pcl::l1skeleton::io::writePointCloud;

namespace
{
/** One progress line: "stage S: h=H iterations=I non-branch=A branch=B bridge=C removed=D". */
struct StageLine
{
  int stage = 0;
  double h = 0.0;
  int iterations = 0;
  long long samples = 0; //!< A + B + C + D
};

std::vector<StageLine>
stageLines(const std::string& stderr_text)
{
  static const std::regex pattern("^stage ([0-9]+): h=([^ ]+) iterations=([0-9]+) "
                                  "non-branch=([0-9]+) branch=([0-9]+) bridge=([0-9]+) "
                                  "removed=([0-9]+)$");
  std::vector<StageLine> lines;
  std::istringstream in(stderr_text);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, pattern))
      continue;
    StageLine s;
    s.stage = std::stoi(m[1]);
    s.h = std::stod(m[2]);
    s.iterations = std::stoi(m[3]);
    s.samples = std::stoll(m[4]) + std::stoll(m[5]) + std::stoll(m[6]) + std::stoll(m[7]);
    lines.push_back(s);
  }
  return lines;
}

/** The help text cut into one entry per option ("--mu X ... [default: 0.35]"), keyed by the
 *  option's long name; continuation lines are joined to their option. */
std::map<std::string, std::string>
helpEntries(const std::string& help)
{
  std::map<std::string, std::string> entries;
  std::istringstream in(help);
  std::string line, current;
  static const std::regex option_line("^  (-[a-z], )?(--[a-z0-9-]+)( .*)?$");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, option_line)) {
      current = m[2];
      entries[current] = line;
    }
    else if (!current.empty() && line.rfind("        ", 0) == 0)
      entries[current] += " " + line.substr(line.find_first_not_of(' '));
    else
      current.clear();
  }
  return entries;
}

/** The text inside "[default: ...]" of an entry, or "<none>". */
std::string
shownDefault(const std::string& entry)
{
  const std::size_t start = entry.find("[default: ");
  const std::size_t end = entry.find(']', start);
  if (start == std::string::npos || end == std::string::npos)
    return "<none>";
  return entry.substr(start + 10, end - start - 10);
}

class CliOptions : public ::testing::Test
{
protected:
  void
  SetUp() override
  {
    folder_ = freshFolder(::testing::UnitTest::GetInstance()->current_test_info()->name());
    input_ = folder_ + "/y.pcd";
    cloud_size_ = 1500;
    std::string error;
    ASSERT_TRUE(writePointCloud(input_, yScan(static_cast<int>(cloud_size_ / 3), 21), error))
        << error;
  }

  /** Run on the Y into a new output file; returns the run and the output's bytes ("" when
   *  none was written). One thread unless options say otherwise: the machine running the
   *  tests is shared, and the result does not depend on it. */
  std::pair<ToolRun, std::string>
  skeletonWith(const std::vector<std::string>& options)
  {
    const std::string tag = "run" + std::to_string(runs_++);
    const std::string output = folder_ + "/" + tag + ".ply";
    std::vector<std::string> args = {input_, output};
    args.insert(args.end(), options.begin(), options.end());
    if (std::find(options.begin(), options.end(), "--threads") == options.end())
      args.insert(args.end(), {"--threads", "1"});
    ToolRun run = runTool(args, folder_, tag);
    return {run, fs::exists(output) ? readBytes(output) : std::string()};
  }

  /** The default sample count: the ratio, raised to the minimum (Parameters' documentation). */
  long long
  defaultSamples() const
  {
    const pcl::l1skeleton::Parameters d;
    return std::max(std::llround(d.sample_ratio * static_cast<double>(cloud_size_)),
                    static_cast<long long>(std::min<std::size_t>(
                        static_cast<std::size_t>(d.min_sample_count), cloud_size_)));
  }

  std::string folder_;
  std::string input_;
  std::size_t cloud_size_ = 0;
  int runs_ = 0;
};

} // namespace

TEST_F(CliOptions, HelpListsEveryOptionWithTheLibraryDefault)
{
  const ToolRun help = runTool({"--help"}, folder_, "help");
  ASSERT_EQ(help.exit_code, 0) << help.err;
  EXPECT_EQ(help.err, "");
  EXPECT_EQ(help.out.rfind("Usage: pcl_l1_skeleton INPUT OUTPUT [options]\n", 0), 0u) << help.out;
  EXPECT_EQ(runTool({"-h"}, folder_, "h").out, help.out);

  // The defaults are those of Parameters, which L1MedialSkeleton starts from.
  const pcl::l1skeleton::Parameters d;
  const auto number = [](auto v) { return static_cast<double>(v); };
  const std::map<std::string, double> numeric = {
      {"--mu", d.mu},
      {"--h0", d.initial_radius},
      {"--h0-factor", d.initial_radius_factor},
      {"--growth", d.growth_ratio},
      {"--min-relative-growth", d.min_relative_growth},
      {"--density-radius", d.density_radius_ratio},
      {"--sigma-k", number(d.sigma_smoothing_k)},
      {"--branch-threshold", d.branch_threshold},
      {"--tracing-cosine", d.tracing_cosine},
      {"--min-branch-size", number(d.min_branch_size)},
      {"--samples", number(d.sample_count)},
      {"--sample-ratio", d.sample_ratio},
      {"--min-samples", number(d.min_sample_count)},
      {"--max-iterations", number(d.max_iterations_per_stage)},
      {"--tolerance", d.convergence_tolerance},
      {"--relaxation", d.relaxation},
      {"--max-stages", number(d.max_stages)},
      {"--seed", number(d.seed)},
      {"--threads", number(d.threads)},
  };
  const std::map<std::string, std::string> words = {
      {"--no-density", d.density_weighting ? "on" : "off"},
      {"--no-recentering", d.recentering ? "on" : "off"},
      {"--attraction",
       d.attraction_weight == pcl::l1skeleton::AttractionWeight::L1Median ? "l1" : "gaussian"},
  };
  const auto entries = helpEntries(help.out);
  for (const auto& [name, value] : numeric) {
    ASSERT_EQ(entries.count(name), 1u) << name << " missing from\n" << help.out;
    const std::string shown = shownDefault(entries.at(name));
    char* end = nullptr;
    const double parsed = std::strtod(shown.c_str(), &end);
    EXPECT_TRUE(end != shown.c_str() && *end == '\0') << name << ": " << entries.at(name);
    EXPECT_EQ(parsed, value) << name << ": " << entries.at(name);
  }
  for (const auto& [name, value] : words) {
    ASSERT_EQ(entries.count(name), 1u) << name << " missing from\n" << help.out;
    EXPECT_EQ(shownDefault(entries.at(name)), value) << name;
  }
  for (const std::string name : {"--quiet", "--help", "--version"})
    EXPECT_EQ(entries.count(name), 1u) << name << " missing";
  EXPECT_NE(entries.at("--help").find("-h, --help"), std::string::npos);
  EXPECT_EQ(entries.size(), numeric.size() + words.size() + 3) << help.out;
  // Every entry says what the option does, beyond its name and value.
  for (const auto& [name, entry] : entries)
    EXPECT_GT(entry.size(), 40u) << name << ": " << entry;

  // --help wins over the positional arguments and writes nothing.
  const std::string out = folder_ + "/help.ply";
  const ToolRun with_args = runTool({input_, out, "--help"}, folder_, "help_args");
  EXPECT_EQ(with_args.exit_code, 0);
  EXPECT_EQ(with_args.out, help.out);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliOptions, VersionPrintsAVersionNumber)
{
  const ToolRun run = runTool({"--version"}, folder_, "version");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_TRUE(std::regex_match(run.out, std::regex("pcl_l1_skeleton [0-9]+\\.[0-9]+\\.[0-9]+\n")))
      << run.out;
}

TEST_F(CliOptions, ProgressLinesFollowTheStagesAndQuietRemovesThem)
{
  const pcl::l1skeleton::Parameters d;
  const auto [run, bytes] = skeletonWith({});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<StageLine> lines = stageLines(run.err);
  ASSERT_FALSE(lines.empty()) << run.err;
  ASSERT_LE(lines.size(), static_cast<std::size_t>(d.max_stages));
  const long long samples = defaultSamples();
  for (std::size_t k = 0; k < lines.size(); ++k) {
    EXPECT_EQ(lines[k].stage, static_cast<int>(k));
    EXPECT_EQ(lines[k].samples, samples) << "stage " << k;
    EXPECT_GE(lines[k].iterations, 1);
    EXPECT_LE(lines[k].iterations, d.max_iterations_per_stage);
    if (k > 0) {
      // h_k = max(h0 + k * growth * h0, (1 + min relative growth) h_{k-1}), to the 6
      // digits printed.
      const double additive = lines[0].h * (1.0 + static_cast<double>(k) * d.growth_ratio);
      EXPECT_NEAR(lines[k].h, std::max(additive, (1.0 + d.min_relative_growth) * lines[k - 1].h),
                  1e-5 * lines[k].h)
          << "stage " << k;
    }
  }

  const auto [quiet, quiet_bytes] = skeletonWith({"--quiet"});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("stage "), std::string::npos) << quiet.err;
  EXPECT_TRUE(quiet_bytes == bytes) << "a different skeleton";
  const auto summary = summaryOf(run.out), quiet_summary = summaryOf(quiet.out);
  for (const char* key : {"input_points", "points_used", "nodes", "edges", "branches",
                          "junctions", "ends", "components", "loops"}) {
    ASSERT_EQ(summary.count(key), 1u) << key << " missing from\n" << run.out;
    EXPECT_EQ(quiet_summary.at(key), summary.at(key)) << key;
  }
  char* end = nullptr;
  const double seconds = std::strtod(summary.at("time_s").c_str(), &end);
  EXPECT_EQ(*end, '\0');
  EXPECT_GT(seconds, 0.0);
}

TEST_F(CliOptions, SamplingAndStageOptionsShowInTheProgress)
{
  // Exact sample counts and caps: each line's labels add up to the samples drawn.
  const auto expect_stages = [&](const std::vector<std::string>& options, long long samples,
                                 std::size_t max_lines,
                                 int max_iterations) -> std::vector<StageLine> {
    std::string shown;
    for (const std::string& o : options)
      shown += o + " ";
    SCOPED_TRACE(shown);
    const auto [run, bytes] = skeletonWith(options);
    // Few samples may find no branch (exit 1): the stages ran all the same.
    EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 1) << run.err;
    EXPECT_EQ(run.exit_code == 0, !bytes.empty());
    const std::vector<StageLine> lines = stageLines(run.err);
    EXPECT_FALSE(lines.empty()) << run.err;
    EXPECT_LE(lines.size(), max_lines);
    for (const StageLine& line : lines) {
      EXPECT_EQ(line.samples, samples);
      EXPECT_LE(line.iterations, max_iterations);
    }
    return lines;
  };
  expect_stages({"--samples", "200", "--max-iterations", "4", "--max-stages", "2"}, 200, 2, 4);
  // The default minimum (more than this cloud's 1500 points) would hide the ratio.
  expect_stages({"--sample-ratio", "0.3", "--min-samples", "1", "--max-stages", "1"}, 450, 1, 30);
  expect_stages({"--sample-ratio=0.001", "--min-samples=12", "--max-stages=2"}, 12, 2, 30);

  // h0 given, and its growth: h_k = h0 (1 + k growth).
  const auto lines =
      expect_stages({"--h0", "0.05", "--growth", "1", "--max-stages", "3", "--max-iterations", "2"},
                    defaultSamples(), 3, 2);
  for (std::size_t k = 0; k < lines.size(); ++k)
    EXPECT_NEAR(lines[k].h, 0.05 * static_cast<double>(k + 1), 1e-9) << "stage " << k;

  // A floor on the relative growth above the additive step: h_k = h0 3^k.
  const auto relative = expect_stages({"--h0", "0.05", "--growth", "0.5", "--min-relative-growth",
                                       "2", "--max-stages", "3", "--max-iterations", "2"},
                                      defaultSamples(), 3, 2);
  ASSERT_EQ(relative.size(), 3u);
  for (std::size_t k = 0; k < relative.size(); ++k)
    EXPECT_NEAR(relative[k].h, 0.05 * std::pow(3.0, static_cast<double>(k)), 1e-9) << "stage " << k;

  // The automatic h0 is proportional to the factor.
  const auto factor2 =
      expect_stages({"--max-stages", "1", "--max-iterations", "1"}, defaultSamples(), 1, 1);
  const auto factor1 = expect_stages(
      {"--h0-factor", "1", "--max-stages", "1", "--max-iterations", "1"}, defaultSamples(), 1, 1);
  ASSERT_FALSE(factor1.empty() || factor2.empty());
  const pcl::l1skeleton::Parameters d;
  EXPECT_NEAR(factor1[0].h * d.initial_radius_factor, factor2[0].h, 1e-5 * factor2[0].h);
}

TEST_F(CliOptions, EveryAlgorithmOptionChangesTheSkeleton)
{
  const auto [base_run, base] = skeletonWith({"--quiet"});
  ASSERT_EQ(base_run.exit_code, 0) << base_run.err;
  ASSERT_FALSE(base.empty());
  // Deterministic: the same command gives the same bytes, so a difference below comes from
  // the option.
  EXPECT_TRUE(skeletonWith({"--quiet"}).second == base) << "two runs differ";

  const std::vector<std::vector<std::string>> changing = {
      {"--samples", "50"},
      {"--no-recentering"},      {"--no-density"},
      {"--attraction", "gaussian"}, {"--mu", "0.2"},
      {"--sigma-k", "8"},        {"--branch-threshold", "0.8"},
      {"--tracing-cosine", "-0.95"}, {"--density-radius", "0.8"},
      {"--tolerance", "0.01"},   {"--min-branch-size", "60"},
  };
  for (std::vector<std::string> options : changing) {
    SCOPED_TRACE(options[0]);
    options.push_back("--quiet");
    const auto [run, bytes] = skeletonWith(options);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(bytes != base) << "the same skeleton as without the option";
  }
  // The seed draws the samples; the default minimum takes all of this small cloud's points,
  // so the seed is compared where the samples are a subset.
  const auto [seed0_run, seed0] = skeletonWith({"--quiet", "--samples", "300"});
  const auto [seed5_run, seed5] = skeletonWith({"--quiet", "--samples", "300", "--seed", "5"});
  ASSERT_EQ(seed0_run.exit_code, 0) << seed0_run.err;
  ASSERT_EQ(seed5_run.exit_code, 0) << seed5_run.err;
  EXPECT_TRUE(seed5 != seed0) << "--seed did not change the skeleton";
}

TEST_F(CliOptions, SpellingsAndThreadsDoNotChangeTheSkeleton)
{
  const auto [base_run, base] = skeletonWith({"--quiet", "--mu", "0.3"});
  ASSERT_EQ(base_run.exit_code, 0) << base_run.err;
  // --name=VALUE, options before the positional arguments, "--" before them, the explicit
  // default, and any thread count: the same skeleton.
  const std::vector<std::vector<std::string>> same = {
      {"--quiet", "--mu=0.3"},
      {"--quiet", "--mu", "0.3", "--attraction", "l1"},
      {"--mu", "+0.3", "--quiet", "--threads", "1"},
      {"--mu", "3e-1", "--quiet", "--threads", "2"},
  };
  for (const auto& options : same) {
    SCOPED_TRACE(options[1]);
    const auto [run, bytes] = skeletonWith(options);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(bytes == base) << "a different skeleton";
  }
  const std::string out = folder_ + "/first.ply";
  const ToolRun first =
      runTool({"--quiet", "--threads", "1", "--mu", "0.3", "--", input_, out}, folder_, "first");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_TRUE(readBytes(out) == base) << "a different skeleton";
}
