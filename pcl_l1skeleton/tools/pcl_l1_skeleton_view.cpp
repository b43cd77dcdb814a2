/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * pcl_l1_skeleton_view: a point cloud with its skeleton graph, or the contraction of the
 * L1-medial skeleton stage by stage, in pcl::visualization::PCLVisualizer, on screen or
 * rendered off-screen into PNG files.
 */
#include "view_scene.h"

#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/skeleton_io.h>
#include <pcl_l1skeleton/io/text_utils.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>

#include <pcl/console/print.h>
#include <pcl/visualization/pcl_visualizer.h>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace view = pcl::l1skeleton::view;

namespace
{
constexpr int kExitBadFile = 1;
constexpr int kExitBadOption = 2;

void
printUsage(std::ostream& out)
{
  out << "Usage: pcl_l1_skeleton_view INPUT_CLOUD SKELETON.ply [options]\n"
         "       pcl_l1_skeleton_view INPUT_CLOUD --contraction [SKELETON.ply] [options]\n"
         "\n"
         "Show a point cloud (grey) with its skeleton graph: nodes and edges coloured by\n"
         "branch, junctions as red spheres, ends as blue spheres. The skeleton is drawn over\n"
         "the cloud, never hidden by it.\n"
         "\n"
         "  INPUT_CLOUD    .pcd, .ply, .xyz, .txt or .csv\n"
         "  SKELETON.ply   a skeleton graph as written by the library (writeSkeleton)\n"
         "\n"
         "Options:\n"
         "  --radius         draw each node's radius as a translucent sphere\n"
         "  --contraction    run the L1-medial skeleton (library defaults) on INPUT_CLOUD and\n"
         "                   show its samples as they contract: non-branch red, branch green,\n"
         "                   bridge blue, removed hidden. At the end the skeleton is drawn\n"
         "                   over the last state: SKELETON.ply when given, else the one the\n"
         "                   run computed.\n"
         "  --seed S         with --contraction: seed of the method's random samples\n"
         "                   (setSeed; default the library's, 0), to watch another draw\n"
         "  --screenshot F   render off-screen into the PNG file F and exit, no window; with\n"
         "                   --contraction also F_stageKK.png at the end of every stage KK\n"
         "                   (00, 01, ...), F being the final state\n"
         "  --size WxH       window or picture size in pixels (default 800x600)\n"
         "  --help           show this help\n"
         "\n"
         "Exit status: 0 on success, 1 for a file that cannot be read or written, a cloud\n"
         "the method cannot skeletonize or no X display, 2 for bad options.\n";
}

int
fail(int status, const std::string& message)
{
  std::cerr << "pcl_l1_skeleton_view: " << message << "\n";
  if (status == kExitBadOption)
    std::cerr << "Run pcl_l1_skeleton_view --help for the usage.\n";
  return status;
}

/** \brief Parse "WxH" with both in [16, 16384]. */
bool
parseSize(const std::string& text, int& width, int& height)
{
  const std::size_t x = text.find('x');
  if (x == std::string::npos)
    return false;
  const auto parse = [](const std::string& digits, int& value) {
    if (digits.empty() || digits.size() > 5 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      return false;
    value = std::atoi(digits.c_str());
    return value >= 16 && value <= 16384;
  };
  return parse(text.substr(0, x), width) && parse(text.substr(x + 1), height);
}

bool
endsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/** \brief F.png -> F_stageKK.png. */
std::string
stagePath(const std::string& screenshot, int stage)
{
  char suffix[32];
  std::snprintf(suffix, sizeof(suffix), "_stage%02d.png", stage);
  return screenshot.substr(0, screenshot.size() - 4) + suffix;
}

struct Options
{
  std::string cloud_path, skeleton_path, screenshot;
  bool radius = false, contraction = false;
  std::optional<std::uint64_t> seed; // unset: the library's default seed
  int width = 800, height = 600;
};

/** \brief Parse the command line; returns -1 to go on, else the exit status. */
int
parseOptions(int argc, char** argv, Options& options)
{
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      printUsage(std::cout);
      return EXIT_SUCCESS;
    }
    if (arg == "--radius")
      options.radius = true;
    else if (arg == "--contraction")
      options.contraction = true;
    else if (arg == "--seed") {
      if (i + 1 >= argc)
        return fail(kExitBadOption, "option " + arg + " needs a value");
      const std::string value = argv[++i];
      std::uint64_t seed = 0;
      if (!pcl::l1skeleton::io::parseUnsigned(value, seed))
        return fail(kExitBadOption,
                    "invalid value '" + value + "' for --seed (expected a non-negative integer)");
      options.seed = seed;
    }
    else if (arg == "--screenshot" || arg == "--size") {
      if (i + 1 >= argc)
        return fail(kExitBadOption, "option " + arg + " needs a value");
      const std::string value = argv[++i];
      if (arg == "--size" && !parseSize(value, options.width, options.height))
        return fail(kExitBadOption, "invalid value '" + value +
                                        "' for --size (expected WxH, each from 16 to 16384)");
      if (arg == "--screenshot") {
        if (!endsWith(value, ".png") || value.size() == 4)
          return fail(kExitBadOption, "invalid value '" + value +
                                          "' for --screenshot (expected a file name ending in .png)");
        options.screenshot = value;
      }
    }
    else if (arg.size() > 1 && arg[0] == '-')
      return fail(kExitBadOption, "unknown option " + arg);
    else
      positional.push_back(arg);
  }
  const std::size_t least = options.contraction ? 1 : 2;
  if (positional.size() < least || positional.size() > 2)
    return fail(kExitBadOption,
                std::string("expected INPUT_CLOUD") +
                    (options.contraction ? " and an optional SKELETON.ply" : " and SKELETON.ply") +
                    ", got " + std::to_string(positional.size()) + " positional argument(s)");
  if (options.seed && !options.contraction)
    return fail(kExitBadOption, "--seed applies to --contraction only (a SKELETON.ply is drawn "
                                "as it is)");
  options.cloud_path = positional[0];
  if (positional.size() == 2)
    options.skeleton_path = positional[1];
  return -1;
}

/** \brief The visualizer with a second renderer layered on top of its own: the skeleton
 *  and the samples lie inside the scanned surface, so drawn in the same depth buffer as
 *  the cloud they would be hidden by it. Both layers share one camera. */
class Scene
{
public:
  Scene(const Options& options, const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud)
    : offscreen_(!options.screenshot.empty())
  {
    auto base = vtkSmartPointer<vtkRenderer>::New();
    auto window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(offscreen_ ? 1 : 0);
    window->SetNumberOfLayers(2);
    // No multisampling: blended edge pixels would take colours that are no branch's.
    window->SetMultiSamples(0);
    // Off-screen there is nobody to interact with, so no interactor is made.
    viewer_ = std::make_unique<pcl::visualization::PCLVisualizer>(
        base, window, "pcl_l1_skeleton_view", !offscreen_);
    viewer_->setSize(options.width, options.height);
    viewer_->setBackgroundColor(view::kBackgroundColour[0] / 255.0,
                                view::kBackgroundColour[1] / 255.0,
                                view::kBackgroundColour[2] / 255.0);

    pcl::visualization::PointCloudColorHandlerCustom<pcl::PointXYZ> grey(
        cloud, view::kCloudColour[0], view::kCloudColour[1], view::kCloudColour[2]);
    viewer_->addPointCloud<pcl::PointXYZ>(cloud, grey, "cloud");
    viewer_->setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_POINT_SIZE, 2,
                                              "cloud");

    overlay_ = vtkSmartPointer<vtkRenderer>::New();
    overlay_->SetLayer(1);
    overlay_->InteractiveOff();
    overlay_->SetActiveCamera(base->GetActiveCamera());
    window->AddRenderer(overlay_);

    // Fit the whole cloud: set the direction, then let resetCamera choose the distance.
    const view::ViewPose pose = view::viewPoseOf(*cloud);
    const Eigen::Vector3d eye = pose.centre + pose.towards_camera;
    viewer_->setCameraPosition(eye.x(), eye.y(), eye.z(), pose.centre.x(), pose.centre.y(),
                               pose.centre.z(), pose.up.x(), pose.up.y(), pose.up.z());
    viewer_->resetCamera();
    diagonal_ = view::boundingDiagonal(*cloud);
  }

  /** \brief Show the skeleton graph (replacing the one shown before). */
  void
  showSkeleton(const pcl::CurveSkeleton& skeleton, bool radius)
  {
    for (auto& actor : skeleton_actors_)
      overlay_->RemoveActor(actor);
    skeleton_actors_.clear();
    const double marker = 0.012 * diagonal_;
    add(view::makeEdgeActor(skeleton, 3.0f));
    add(view::makeNodeActor(skeleton, 6.0f));
    add(view::makeMarkerActor(skeleton, 3, std::numeric_limits<int>::max(), marker,
                              view::kJunctionColour));
    add(view::makeMarkerActor(skeleton, 1, 1, marker, view::kEndColour));
    if (radius)
      add(view::makeRadiusActor(skeleton, 0.25));
  }

  /** \brief Show the contraction samples (replacing the ones shown before). */
  void
  showSamples(const pcl::PointCloud<pcl::PointXYZ>& samples,
              const std::vector<pcl::SampleLabel>& labels)
  {
    if (samples_actor_)
      overlay_->RemoveActor(samples_actor_);
    samples_actor_ = view::makeSampleActor(samples, labels, 5.0f);
    if (samples_actor_)
      overlay_->AddActor(samples_actor_);
  }

  bool
  save(const std::string& path, std::string& error)
  {
    return view::savePng(*viewer_->getRenderWindow(), path, error);
  }

  /** \brief Draw what changed, on screen; false once the user has closed the window. */
  bool
  refresh()
  {
    if (viewer_->wasStopped())
      return false;
    viewer_->spinOnce(1, true);
    return true;
  }

  void
  interact()
  {
    while (!viewer_->wasStopped())
      viewer_->spinOnce(50, true);
  }

private:
  void
  add(const vtkSmartPointer<vtkActor>& actor)
  {
    if (!actor)
      return;
    overlay_->AddActor(actor);
    skeleton_actors_.push_back(actor);
  }

  bool offscreen_;
  double diagonal_ = 0.0;
  std::unique_ptr<pcl::visualization::PCLVisualizer> viewer_;
  vtkSmartPointer<vtkRenderer> overlay_;
  std::vector<vtkSmartPointer<vtkActor>> skeleton_actors_;
  vtkSmartPointer<vtkActor> samples_actor_;
};
} // namespace

int
main(int argc, char** argv)
{
  Options options;
  const int parsed = parseOptions(argc, argv, options);
  if (parsed >= 0)
    return parsed;

  // Every file is read before any window opens, so a bad file fails fast and without a display.
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::string error;
  if (!pcl::l1skeleton::io::readPointCloud(options.cloud_path, *cloud, error))
    return fail(kExitBadFile, "cannot read the cloud: " + error);
  pcl::CurveSkeleton skeleton;
  if (!options.skeleton_path.empty() &&
      !pcl::l1skeleton::io::readSkeletonPLY(options.skeleton_path, skeleton, error))
    return fail(kExitBadFile, "cannot read the skeleton: " + error);

  // VTK's X11 window aborts the program without a display, even off-screen.
  const char* display = std::getenv("DISPLAY");
  if (std::string(vtkSmartPointer<vtkRenderWindow>::New()->GetClassName()) ==
          "vtkXOpenGLRenderWindow" &&
      (!display || !*display))
    return fail(kExitBadFile, "no X display to render with: set DISPLAY, or run under "
                              "xvfb-run -a for --screenshot");

  const bool offscreen = !options.screenshot.empty();
  Scene scene(options, cloud);

  if (options.contraction) {
    pcl::L1MedialSkeleton<pcl::PointXYZ> method;
    method.setInputCloud(cloud);
    if (options.seed)
      method.setSeed(*options.seed);
    // The observer draws (or saves) while compute() runs; an error while saving a stage
    // cannot stop the run, so the first one is kept and reported after it.
    std::string stage_error;
    method.setObserver([&](const pcl::ContractionState& state) {
      if (!state.samples || !state.labels)
        return;
      if (!offscreen) {
        scene.showSamples(*state.samples, *state.labels);
        scene.refresh();
      }
      else if (state.end_of_stage && stage_error.empty()) {
        scene.showSamples(*state.samples, *state.labels);
        scene.save(stagePath(options.screenshot, state.stage), stage_error);
      }
    });
    pcl::CurveSkeleton computed;
    if (!method.compute(computed))
      return fail(kExitBadFile, "the L1-medial skeleton of " + options.cloud_path +
                                    " could not be computed (see the message above)");
    if (!stage_error.empty())
      return fail(kExitBadFile, stage_error);
    if (options.skeleton_path.empty())
      skeleton = computed;
  }
  scene.showSkeleton(skeleton, options.radius);

  if (offscreen) {
    if (!scene.save(options.screenshot, error))
      return fail(kExitBadFile, error);
    return EXIT_SUCCESS;
  }
  scene.interact();
  return EXIT_SUCCESS;
}
