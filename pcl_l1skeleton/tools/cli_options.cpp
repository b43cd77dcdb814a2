/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include "cli_options.h"

#include <pcl_l1skeleton/io/text_utils.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <system_error>

namespace pcl
{
namespace l1skeleton
{
namespace cli
{
namespace
{
/** One option: how it is spelled, what it does, how its value is applied and how its
 *  default is shown. The table below is the single source of both parsing and usage. */
struct Option
{
  std::string name;       //!< with the dashes, "--mu"
  std::string alias;      //!< another spelling ("-h"), or empty
  std::string value_name; //!< shown in the usage; empty for a switch that takes no value
  std::string meaning;    //!< one line
  /** Apply the value (empty for a switch); false with problem set when it is malformed. */
  std::function<bool(const std::string& value, CommandLine&, Skeletonizer&, std::string& problem)>
      apply;
  /** The default as shown in the usage, or null for the tool's own switches. */
  std::function<std::string(const Skeletonizer&)> shown_default;
};

/** Shortest text that reads back as the same double ("0.35", "0.001"). */
std::string
formatReal(double value)
{
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

/** A finite number, the whole token (the I/O library's locale-independent parser). */
bool
parseReal(const std::string& token, double& value)
{
  return io::parseDouble(token, value) && std::isfinite(value);
}

/** A decimal int, the whole token, with an optional sign; out of range is refused. */
bool
parseInteger(const std::string& token, int& value)
{
  const char* first = token.data();
  const char* const last = first + token.size();
  // std::from_chars takes '-' but not '+'; "+-1" must stay an error.
  if (first != last && *first == '+' && first + 1 != last && first[1] != '-')
    ++first;
  const auto result = std::from_chars(first, last, value);
  return first != last && result.ec == std::errc() && result.ptr == last;
}

Option
realOption(const std::string& name,
           const std::string& meaning,
           void (Skeletonizer::*set)(double),
           double (Skeletonizer::*get)() const)
{
  return {name, "", "X", meaning,
          [set](const std::string& value, CommandLine&, Skeletonizer& s, std::string& problem) {
            double v = 0.0;
            if (!parseReal(value, v)) {
              problem = "'" + value + "' is not a finite number";
              return false;
            }
            (s.*set)(v);
            return true;
          },
          [get](const Skeletonizer& s) { return formatReal((s.*get)()); }};
}

Option
integerOption(const std::string& name,
              const std::string& meaning,
              void (Skeletonizer::*set)(int),
              int (Skeletonizer::*get)() const)
{
  return {name, "", "N", meaning,
          [set](const std::string& value, CommandLine&, Skeletonizer& s, std::string& problem) {
            int v = 0;
            if (!parseInteger(value, v)) {
              problem = "'" + value + "' is not an integer";
              return false;
            }
            (s.*set)(v);
            return true;
          },
          [get](const Skeletonizer& s) { return std::to_string((s.*get)()); }};
}

/** A switch that turns an on-by-default feature off. */
Option
disableOption(const std::string& name,
              const std::string& meaning,
              void (Skeletonizer::*set)(bool),
              bool (Skeletonizer::*get)() const)
{
  return {name, "", "", meaning,
          [set](const std::string&, CommandLine&, Skeletonizer& s, std::string&) {
            (s.*set)(false);
            return true;
          },
          [get](const Skeletonizer& s) { return std::string((s.*get)() ? "on" : "off"); }};
}

/** A switch of the tool itself. */
Option
toolSwitch(const std::string& name,
           const std::string& alias,
           const std::string& meaning,
           bool CommandLine::*flag)
{
  return {name, alias, "", meaning,
          [flag](const std::string&, CommandLine& c, Skeletonizer&, std::string&) {
            c.*flag = true;
            return true;
          },
          nullptr};
}

const char*
attractionName(AttractionWeight weight)
{
  return weight == AttractionWeight::GaussianMean ? "gaussian" : "l1";
}

const std::vector<Option>&
options()
{
  static const std::vector<Option> table = [] {
    using S = Skeletonizer;
    std::vector<Option> t;
    t.push_back(realOption("--mu", "strength mu of the conditional repulsion (Eq. 4), in [0, 0.5)",
                           &S::setMu, &S::getMu));
    t.push_back(realOption("--h0", "initial neighbourhood radius h0 in input units; 0: automatic",
                           &S::setInitialRadius, &S::getInitialRadius));
    t.push_back(realOption("--h0-factor",
                           "factor c of the automatic h0 = c * d_bb / cbrt(#points); 1 for fine "
                           "structures",
                           &S::setInitialRadiusFactor, &S::getInitialRadiusFactor));
    t.push_back(realOption("--growth", "radius growth per stage, as a ratio of h0",
                           &S::setRadiusGrowthRatio, &S::getRadiusGrowthRatio));
    t.push_back(realOption("--min-relative-growth",
                           "each stage's radius is at least 1 + X times the last one's; 0: the "
                           "paper's h0 + k * growth * h0 throughout",
                           &S::setMinRelativeRadiusGrowth, &S::getMinRelativeRadiusGrowth));
    t.push_back(realOption("--density-radius",
                           "support of the density weights (Section 4.3), as a ratio of h0",
                           &S::setDensityRadiusRatio, &S::getDensityRadiusRatio));
    t.push_back(integerOption("--sigma-k",
                              "K: sigma (Eq. 2) is smoothed over the K nearest samples "
                              "(up to 2K where --min-samples adds samples)",
                              &S::setSigmaSmoothingK, &S::getSigmaSmoothingK));
    t.push_back(realOption("--branch-threshold",
                           "smoothed sigma above which a sample is a branch candidate, in (1/3, 1)",
                           &S::setBranchThreshold, &S::getBranchThreshold));
    t.push_back(realOption("--tracing-cosine",
                           "tracing goes on while the cosine between successive steps is at most "
                           "this, in [-1, 0)",
                           &S::setTracingCosine, &S::getTracingCosine));
    t.push_back(integerOption("--min-branch-size", "fewest samples of a traced branch",
                              &S::setMinBranchSize, &S::getMinBranchSize));
    t.push_back(integerOption("--samples", "number of samples; 0: use the sample ratio",
                              &S::setSampleCount, &S::getSampleCount));
    t.push_back(realOption("--sample-ratio",
                           "fraction of the input drawn as samples when --samples is 0, in (0, 1]; "
                           "above 40,000 points the samples grow as N^(2/3), not N",
                           &S::setSampleRatio, &S::getSampleRatio));
    t.push_back(integerOption("--min-samples", "fewest samples drawn by ratio (at most the input)",
                              &S::setMinSampleCount, &S::getMinSampleCount));
    t.push_back(integerOption("--max-iterations", "cap on the contraction iterations per stage",
                              &S::setMaxIterationsPerStage, &S::getMaxIterationsPerStage));
    t.push_back(realOption("--tolerance",
                           "a stage ends when the mean step of Eq. (4) per iteration is below "
                           "this * h",
                           &S::setConvergenceTolerance, &S::getConvergenceTolerance));
    t.push_back(realOption("--relaxation",
                           "over-relaxation of the contraction step: each iteration moves a sample "
                           "this many times the step of Eq. (4), in [1, 2); 1: the paper's",
                           &S::setRelaxation, &S::getRelaxation));
    t.push_back(integerOption("--max-stages", "cap on the number of neighbourhood sizes",
                              &S::setMaxStages, &S::getMaxStages));
    t.push_back(disableOption("--no-density", "turn off the density weighting (Section 4.3)",
                              &S::setDensityWeighting, &S::getDensityWeighting));
    t.push_back(disableOption("--no-recentering",
                              "turn off the re-centering by ellipse fitting (Section 4.4)",
                              &S::setRecentering, &S::getRecentering));
    t.push_back({"--attraction", "", "l1|gaussian",
                 "attraction weight: the paper's L1-median or a Gaussian mean",
                 [](const std::string& value, CommandLine&, Skeletonizer& s, std::string& problem) {
                   if (value == attractionName(AttractionWeight::L1Median))
                     s.setAttractionWeight(AttractionWeight::L1Median);
                   else if (value == attractionName(AttractionWeight::GaussianMean))
                     s.setAttractionWeight(AttractionWeight::GaussianMean);
                   else {
                     problem = "'" + value + "' is neither l1 nor gaussian";
                     return false;
                   }
                   return true;
                 },
                 [](const Skeletonizer& s) {
                   return std::string(attractionName(s.getAttractionWeight()));
                 }});
    t.push_back({"--seed", "", "N", "seed of the random sampling (same seed, same skeleton)",
                 [](const std::string& value, CommandLine&, Skeletonizer& s, std::string& problem) {
                   std::uint64_t v = 0;
                   if (!io::parseUnsigned(value, v)) {
                     problem = "'" + value + "' is not an unsigned 64-bit integer";
                     return false;
                   }
                   s.setSeed(v);
                   return true;
                 },
                 [](const Skeletonizer& s) { return std::to_string(s.getSeed()); }});
    t.push_back(integerOption("--threads",
                              "threads; 0: all cores (the result does not depend on it)",
                              &S::setNumberOfThreads, &S::getNumberOfThreads));
    t.push_back(toolSwitch("--quiet", "", "no progress lines on stderr", &CommandLine::quiet));
    t.push_back(toolSwitch("--help", "-h", "print this help and exit", &CommandLine::help));
    t.push_back(toolSwitch("--version", "", "print the version and exit", &CommandLine::version));
    return t;
  }();
  return table;
}

const Option*
findOption(const std::string& name)
{
  for (const Option& option : options())
    if (name == option.name || (!option.alias.empty() && name == option.alias))
      return &option;
  return nullptr;
}

/** left padded to the description column, then the words wrapped at 80 columns with
 *  continuation lines indented to that column. A word is never split, so "[default: 60]"
 *  passed as one word stays on one line. */
std::string
wrapped(std::string left, const std::vector<std::string>& words)
{
  constexpr std::size_t column = 30, width = 80;
  left.resize(std::max(left.size() + 1, column), ' ');
  std::string text = left;
  std::size_t line_length = left.size();
  bool line_empty = true;
  for (const std::string& word : words) {
    if (!line_empty && line_length + 1 + word.size() > width) {
      text += "\n" + std::string(column, ' ');
      line_length = column;
      line_empty = true;
    }
    if (!line_empty) {
      text += ' ';
      ++line_length;
    }
    text += word;
    line_length += word.size();
    line_empty = false;
  }
  return text + "\n";
}

std::vector<std::string>
splitAtSpaces(const std::string& text)
{
  std::vector<std::string> words;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos)
      end = text.size();
    if (end > start)
      words.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return words;
}

} // namespace

bool
parseCommandLine(const std::vector<std::string>& args,
                 CommandLine& command,
                 Skeletonizer& skeletonizer,
                 std::string& error)
{
  std::vector<std::string> positional;
  bool options_ended = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    // A lone "-" is a file name, as for most tools.
    if (options_ended || arg.size() < 2 || arg[0] != '-') {
      positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_ended = true;
      continue;
    }
    const std::size_t equals = arg.rfind("--", 0) == 0 ? arg.find('=') : std::string::npos;
    const std::string name = arg.substr(0, equals);
    const Option* option = findOption(name);
    if (!option) {
      error = "unknown option '" + name + "'";
      return false;
    }
    std::string value;
    if (option->value_name.empty()) {
      if (equals != std::string::npos) {
        error = "option " + option->name + " takes no value";
        return false;
      }
    }
    else if (equals != std::string::npos)
      value = arg.substr(equals + 1);
    else if (i + 1 < args.size())
      value = args[++i]; // taken as is, so negative numbers work: --tracing-cosine -0.8
    else {
      error = "option " + option->name + " needs a value (" + option->value_name + ")";
      return false;
    }
    std::string problem;
    if (!option->apply(value, command, skeletonizer, problem)) {
      error = "option " + option->name + ": " + problem;
      return false;
    }
    if (command.help || command.version)
      return true;
  }
  if (positional.size() != 2) {
    error = "expected INPUT and OUTPUT, got " + std::to_string(positional.size()) +
            " positional argument" + (positional.size() == 1 ? "" : "s");
    return false;
  }
  command.input = positional[0];
  command.output = positional[1];
  return true;
}

std::string
usage(const std::string& program)
{
  const Skeletonizer defaults;
  std::string text =
      "Usage: " + program + " INPUT OUTPUT [options]\n\n"
      "Curve skeleton of a point cloud by the L1-medial skeleton method\n"
      "(Huang et al., SIGGRAPH 2013).\n\n"
      "  INPUT   point cloud: .pcd, .ply, .xyz, .txt or .csv\n"
      "  OUTPUT  skeleton: .ply (nodes x y z radius label branch, and edges),\n"
      "          .obj (v and l lines) or .pcd (nodes only); never the INPUT file\n\n"
      "Options (--name VALUE or --name=VALUE):\n";
  for (const Option& option : options()) {
    std::string left = "  " + (option.alias.empty() ? "" : option.alias + ", ") + option.name;
    if (!option.value_name.empty())
      left += " " + option.value_name;
    std::vector<std::string> words = splitAtSpaces(option.meaning);
    if (option.shown_default)
      words.push_back("[default: " + option.shown_default(defaults) + "]");
    text += wrapped(left, words);
  }
  text += "\nA summary (nodes, edges, branches, junctions, ends, components, loops, time)\n"
          "is printed on stdout. Exit status: 0 success, 1 failure (input, output or\n"
          "algorithm), 2 bad command line or parameter.\n";
  return text;
}

} // namespace cli
} // namespace l1skeleton
} // namespace pcl
