/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include "node_parameters.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <sstream>

namespace pcl
{
namespace l1skeleton
{
namespace ros1
{
namespace
{
using Skeleton = pcl::L1MedialSkeleton<pcl::PointXYZ>;

/** \brief Reads parameters by XmlRpc type: roscpp's typed getParam would round a double given
 *  for an integer and param() would fall back to the default on a wrong type, both silently. */
class ParameterReader
{
public:
  ParameterReader(const ::ros::NodeHandle& nh, std::string& error) : nh_(nh), error_(error) {}

  /** \brief A number (an integer is taken as a double too). */
  void
  number(const std::string& name,
         const std::function<double()>& get,
         const std::function<void(double)>& set)
  {
    XmlRpc::XmlRpcValue value;
    if (!fetch(name, value))
      return;
    if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble)
      set(static_cast<double>(value));
    else if (value.getType() == XmlRpc::XmlRpcValue::TypeInt)
      set(static_cast<int>(value));
    else
      fail(name, "a number", get());
  }

  void
  integer(const std::string& name,
          const std::function<int()>& get,
          const std::function<void(int)>& set)
  {
    XmlRpc::XmlRpcValue value;
    if (!fetch(name, value))
      return;
    if (value.getType() == XmlRpc::XmlRpcValue::TypeInt)
      set(static_cast<int>(value));
    else
      fail(name, "an integer", get());
  }

  void
  boolean(const std::string& name,
          const std::function<bool()>& get,
          const std::function<void(bool)>& set)
  {
    XmlRpc::XmlRpcValue value;
    if (!fetch(name, value))
      return;
    if (value.getType() == XmlRpc::XmlRpcValue::TypeBoolean)
      set(static_cast<bool>(value));
    else
      fail(name, "true or false", get() ? "true" : "false");
  }

  /** \brief The seed: XmlRpc integers are 32-bit, so a larger seed is given as a string of
   *  decimal digits. */
  void
  seed(const std::string& name, Skeleton& skeleton)
  {
    XmlRpc::XmlRpcValue value;
    if (!fetch(name, value))
      return;
    if (value.getType() == XmlRpc::XmlRpcValue::TypeInt && static_cast<int>(value) >= 0) {
      skeleton.setSeed(static_cast<std::uint64_t>(static_cast<int>(value)));
      return;
    }
    if (value.getType() == XmlRpc::XmlRpcValue::TypeString) {
      const std::string text = static_cast<std::string>(value);
      char* end = nullptr;
      errno = 0;
      const unsigned long long seed = std::strtoull(text.c_str(), &end, 10);
      if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos &&
          *end == '\0' && errno == 0) {
        skeleton.setSeed(static_cast<std::uint64_t>(seed));
        return;
      }
    }
    fail(name, "a non-negative integer (or a string of decimal digits)", skeleton.getSeed());
  }

  void
  attractionWeight(const std::string& name, Skeleton& skeleton)
  {
    XmlRpc::XmlRpcValue value;
    if (!fetch(name, value))
      return;
    const std::string text =
        value.getType() == XmlRpc::XmlRpcValue::TypeString ? static_cast<std::string>(value) : "";
    if (text == "l1_median")
      skeleton.setAttractionWeight(AttractionWeight::L1Median);
    else if (text == "gaussian_mean")
      skeleton.setAttractionWeight(AttractionWeight::GaussianMean);
    else
      fail(name, "\"l1_median\" or \"gaussian_mean\"",
           skeleton.getAttractionWeight() == AttractionWeight::L1Median ? "l1_median"
                                                                        : "gaussian_mean");
  }

  bool
  ok() const
  {
    return error_.empty();
  }

private:
  /** \brief False when the parameter is not set or an error was already found. */
  bool
  fetch(const std::string& name, XmlRpc::XmlRpcValue& value)
  {
    return ok() && nh_.hasParam(name) && nh_.getParam(name, value);
  }

  template <typename T>
  void
  fail(const std::string& name, const std::string& expected, const T& fallback)
  {
    std::ostringstream out;
    out << "parameter " << nh_.resolveName(name) << " must be " << expected
        << " (unset, it is " << fallback << ")";
    error_ = out.str();
  }

  const ::ros::NodeHandle& nh_;
  std::string& error_;
};
} // namespace

bool
loadParameters(const ::ros::NodeHandle& nh,
               Skeleton& skeleton,
               MarkerSizes& sizes,
               std::string& error)
{
  error.clear();
  ParameterReader read(nh, error);
  // Applied to copies, so that a failure leaves the caller's skeleton and sizes as they were.
  Skeleton s = skeleton;
  MarkerSizes new_sizes = sizes;
  // Each getter is the default: what the skeleton holds before the call.
  read.number("mu", [&] { return s.getMu(); }, [&](double v) { s.setMu(v); });
  read.number("initial_radius", [&] { return s.getInitialRadius(); },
              [&](double v) { s.setInitialRadius(v); });
  read.number("initial_radius_factor", [&] { return s.getInitialRadiusFactor(); },
              [&](double v) { s.setInitialRadiusFactor(v); });
  read.number("radius_growth_ratio", [&] { return s.getRadiusGrowthRatio(); },
              [&](double v) { s.setRadiusGrowthRatio(v); });
  read.number("min_relative_radius_growth", [&] { return s.getMinRelativeRadiusGrowth(); },
              [&](double v) { s.setMinRelativeRadiusGrowth(v); });
  read.number("density_radius_ratio", [&] { return s.getDensityRadiusRatio(); },
              [&](double v) { s.setDensityRadiusRatio(v); });
  read.integer("sigma_smoothing_k", [&] { return s.getSigmaSmoothingK(); },
               [&](int v) { s.setSigmaSmoothingK(v); });
  read.number("branch_threshold", [&] { return s.getBranchThreshold(); },
              [&](double v) { s.setBranchThreshold(v); });
  read.number("tracing_cosine", [&] { return s.getTracingCosine(); },
              [&](double v) { s.setTracingCosine(v); });
  read.integer("min_branch_size", [&] { return s.getMinBranchSize(); },
               [&](int v) { s.setMinBranchSize(v); });
  read.integer("sample_count", [&] { return s.getSampleCount(); },
               [&](int v) { s.setSampleCount(v); });
  read.number("sample_ratio", [&] { return s.getSampleRatio(); },
              [&](double v) { s.setSampleRatio(v); });
  read.integer("min_sample_count", [&] { return s.getMinSampleCount(); },
               [&](int v) { s.setMinSampleCount(v); });
  read.integer("max_iterations_per_stage", [&] { return s.getMaxIterationsPerStage(); },
               [&](int v) { s.setMaxIterationsPerStage(v); });
  read.number("convergence_tolerance", [&] { return s.getConvergenceTolerance(); },
              [&](double v) { s.setConvergenceTolerance(v); });
  read.number("relaxation", [&] { return s.getRelaxation(); },
              [&](double v) { s.setRelaxation(v); });
  read.integer("max_stages", [&] { return s.getMaxStages(); },
               [&](int v) { s.setMaxStages(v); });
  read.boolean("density_weighting", [&] { return s.getDensityWeighting(); },
               [&](bool v) { s.setDensityWeighting(v); });
  read.boolean("recentering", [&] { return s.getRecentering(); },
               [&](bool v) { s.setRecentering(v); });
  read.attractionWeight("attraction_weight", s);
  read.seed("seed", s);
  read.integer("threads", [&] { return s.getNumberOfThreads(); },
               [&](int v) { s.setNumberOfThreads(v); });
  read.number("line_width", [&] { return new_sizes.line_width; },
              [&](double v) { new_sizes.line_width = v; });
  read.number("junction_size", [&] { return new_sizes.junction_size; },
              [&](double v) { new_sizes.junction_size = v; });
  if (!read.ok())
    return false;

  const std::string invalid = s.getParameters().validate();
  if (!invalid.empty()) {
    error = "invalid parameter in " + nh.getNamespace() + ": " + invalid;
    return false;
  }
  if (!std::isfinite(new_sizes.line_width) || new_sizes.line_width < 0.0 ||
      !std::isfinite(new_sizes.junction_size) || new_sizes.junction_size < 0.0) {
    error = "parameters " + nh.resolveName("line_width") + " and " +
            nh.resolveName("junction_size") + " must be non-negative (0: automatic)";
    return false;
  }
  skeleton = s;
  sizes = new_sizes;
  return true;
}

} // namespace ros1
} // namespace l1skeleton
} // namespace pcl
