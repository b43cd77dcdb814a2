/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
// Every invalid parameter is refused before any work, with a message that names it and
// gives the bad value, both from Parameters::validate() and on PCL's console.

#include "robustness/robustness_checks.h"

#include <pcl_l1skeleton/synthetic/shapes.h>

#include <pcl/console/print.h>

#include <functional>
#include <limits>

using pcl::l1skeleton::Parameters;

namespace
{
struct BadParameter
{
  const char* name;                       //!< how the message must start
  std::function<void(Parameters&)> spoil; //!< makes one parameter invalid
  const char* value;                      //!< how the bad value must be printed
};

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

std::vector<BadParameter>
badParameters()
{
  return {
      {"mu ", [](Parameters& p) { p.mu = -0.1; }, "-0.1"},
      {"mu ", [](Parameters& p) { p.mu = 0.5; }, "0.5"},
      {"mu ", [](Parameters& p) { p.mu = kNaN; }, "nan"},
      {"initial radius h0 ", [](Parameters& p) { p.initial_radius = -1.0; }, "-1"},
      {"initial radius h0 ", [](Parameters& p) { p.initial_radius = kInf; }, "inf"},
      {"initial radius factor ", [](Parameters& p) { p.initial_radius_factor = 0.0; }, "0"},
      {"initial radius factor ", [](Parameters& p) { p.initial_radius_factor = -2.0; }, "-2"},
      {"radius growth ratio ", [](Parameters& p) { p.growth_ratio = 0.0; }, "0"},
      {"radius growth ratio ", [](Parameters& p) { p.growth_ratio = kNaN; }, "nan"},
      {"minimum relative radius growth ", [](Parameters& p) { p.min_relative_growth = -0.25; }, "-0.25"},
      {"minimum relative radius growth ", [](Parameters& p) { p.min_relative_growth = kInf; }, "inf"},
      {"density radius ratio ", [](Parameters& p) { p.density_radius_ratio = -0.5; }, "-0.5"},
      {"sigma smoothing K ", [](Parameters& p) { p.sigma_smoothing_k = 0; }, "0"},
      {"branch threshold ", [](Parameters& p) { p.branch_threshold = 0.3; }, "0.3"},
      {"branch threshold ", [](Parameters& p) { p.branch_threshold = 1.0; }, "1"},
      {"tracing cosine ", [](Parameters& p) { p.tracing_cosine = 0.0; }, "0"},
      {"tracing cosine ", [](Parameters& p) { p.tracing_cosine = -1.5; }, "-1.5"},
      {"minimum branch size ", [](Parameters& p) { p.min_branch_size = 1; }, "1"},
      {"sample count ", [](Parameters& p) { p.sample_count = -5; }, "-5"},
      {"sample ratio ", [](Parameters& p) { p.sample_ratio = 0.0; }, "0"},
      {"sample ratio ", [](Parameters& p) { p.sample_ratio = 1.5; }, "1.5"},
      {"minimum sample count ", [](Parameters& p) { p.min_sample_count = 0; }, "0"},
      {"iterations per stage ", [](Parameters& p) { p.max_iterations_per_stage = 0; }, "0"},
      {"convergence tolerance ", [](Parameters& p) { p.convergence_tolerance = -1e-3; }, "-0.001"},
      {"relaxation ", [](Parameters& p) { p.relaxation = 0.5; }, "0.5"},
      {"relaxation ", [](Parameters& p) { p.relaxation = 2.0; }, "2"},
      {"relaxation ", [](Parameters& p) { p.relaxation = kNaN; }, "nan"},
      {"maximum number of stages ", [](Parameters& p) { p.max_stages = 0; }, "0"},
      {"thread count ", [](Parameters& p) { p.threads = -1; }, "-1"},
  };
}
} // namespace

TEST(Parameters, DefaultsAndBoundaryValuesAreValid)
{
  Parameters p;
  EXPECT_EQ(p.validate(), "");
  p.mu = 0.0;             // no repulsion: allowed
  p.sample_count = 0;     // 0 selects the ratio
  p.initial_radius = 0.0; // 0 selects the automatic h0
  p.sample_ratio = 1.0;   // every point a sample
  p.tracing_cosine = -1.0;
  p.convergence_tolerance = 0.0;
  p.relaxation = 1.0; // the paper's iteration
  p.threads = 0;
  EXPECT_EQ(p.validate(), "");
}

TEST(Parameters, ValidateNamesTheBadParameterAndItsValue)
{
  for (const auto& bad : badParameters()) {
    Parameters p;
    bad.spoil(p);
    const std::string message = p.validate();
    SCOPED_TRACE(message);
    EXPECT_EQ(message.rfind(bad.name, 0), 0u) << "expected to start with '" << bad.name << "'";
    EXPECT_NE(message.find(std::string("got ") + bad.value), std::string::npos);
  }
}

TEST(Parameters, ComputeRefusesEachBadParameterAndSaysWhich)
{
  pcl::console::setVerbosityLevel(pcl::console::L_WARN);
  const auto cloud = robust::toCloud(robust::scanOf(pcl::l1skeleton::synthetic::makeY(), 600));
  for (const auto& bad : badParameters()) {
    Parameters p;
    bad.spoil(p);
    SCOPED_TRACE(p.validate());
    pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
    skel.setInputCloud(cloud);
    skel.setParameters(p);
    robust::StderrCapture capture;
    const auto run = robust::runChecked(skel, cloud->size());
    const std::string printed = capture.text();
    EXPECT_FALSE(run.ok);
    EXPECT_NE(printed.find("Invalid parameter: " + std::string(bad.name)), std::string::npos)
        << printed;
    // Refused before any work: no time spent on the cloud.
    EXPECT_LT(run.seconds, 0.5);
  }
}

TEST(Parameters, SettersReachValidation)
{
  // The setters store what validate() checks: one bad setter is enough to refuse.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  const auto cloud = robust::toCloud(robust::scanOf(pcl::l1skeleton::synthetic::makeY(), 600));
  const std::vector<std::function<void(pcl::L1MedialSkeleton<pcl::PointXYZ>&)>> setters = {
      [](auto& s) { s.setMu(0.75); },
      [](auto& s) { s.setInitialRadius(-0.1); },
      [](auto& s) { s.setInitialRadiusFactor(0.0); },
      [](auto& s) { s.setRadiusGrowthRatio(-1.0); },
      [](auto& s) { s.setMinRelativeRadiusGrowth(-1.0); },
      [](auto& s) { s.setDensityRadiusRatio(0.0); },
      [](auto& s) { s.setSigmaSmoothingK(-3); },
      [](auto& s) { s.setBranchThreshold(2.0); },
      [](auto& s) { s.setTracingCosine(0.5); },
      [](auto& s) { s.setMinBranchSize(0); },
      [](auto& s) { s.setSampleCount(-1); },
      [](auto& s) { s.setSampleRatio(-0.05); },
      [](auto& s) { s.setMinSampleCount(-1); },
      [](auto& s) { s.setMaxIterationsPerStage(-1); },
      [](auto& s) { s.setConvergenceTolerance(kNaN); },
      [](auto& s) { s.setRelaxation(0.0); },
      [](auto& s) { s.setMaxStages(-2); },
      [](auto& s) { s.setNumberOfThreads(-4); },
  };
  for (std::size_t k = 0; k < setters.size(); ++k) {
    SCOPED_TRACE(k);
    pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
    skel.setInputCloud(cloud);
    setters[k](skel);
    EXPECT_NE(skel.getParameters().validate(), "");
    EXPECT_FALSE(robust::runChecked(skel, cloud->size()).ok);
  }
}
