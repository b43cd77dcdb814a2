/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include "view_scene.h"

#include <Eigen/Eigenvalues>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace pcl
{
namespace l1skeleton
{
namespace view
{
namespace
{
bool
isFinite(const pcl::PointXYZ& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

bool
validEdge(const pcl::Vertices& edge, std::size_t num_nodes)
{
  if (edge.vertices.size() != 2)
    return false;
  const auto a = static_cast<std::size_t>(edge.vertices[0]);
  const auto b = static_cast<std::size_t>(edge.vertices[1]);
  return a < num_nodes && b < num_nodes && a != b;
}

int
branchOf(const CurveSkeleton& skeleton, std::size_t node)
{
  return node < skeleton.node_branch.size() ? skeleton.node_branch[node] : -1;
}

vtkSmartPointer<vtkUnsignedCharArray>
makeColours(const char* name)
{
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName(name);
  colours->SetNumberOfComponents(3);
  return colours;
}

void
addColour(vtkUnsignedCharArray& colours, const Rgb& colour)
{
  colours.InsertNextTypedTuple(colour.data());
}

/** \brief Points and lines carry no normals: drawn without lighting they keep their exact
 *  colours, whatever their direction. */
vtkSmartPointer<vtkActor>
unlitActor(vtkPolyData* data, bool cell_colours)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOn();
  if (cell_colours)
    mapper->SetScalarModeToUseCellData();
  else
    mapper->SetScalarModeToUsePointData();
  // Unsigned char RGB scalars are the colours themselves, not values to look up.
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  return actor;
}

/** \brief Spheres of the given radii and colours, one glyph filter for all of them so that
 *  a skeleton of thousands of nodes is one actor. */
vtkSmartPointer<vtkActor>
sphereActor(vtkPoints* centres, vtkFloatArray* radii, vtkUnsignedCharArray* colours)
{
  vtkNew<vtkPolyData> seeds;
  seeds->SetPoints(centres);
  seeds->GetPointData()->AddArray(radii);
  seeds->GetPointData()->AddArray(colours);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);

  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(seeds);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, radii->GetName());
  // Input array 3 is the colour of vtkGlyph3D, copied to every point of the glyph.
  glyphs->SetInputArrayToProcess(3, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, colours->GetName());
  glyphs->SetScaleModeToScaleByScalar();
  glyphs->SetScaleFactor(1.0);
  glyphs->ClampingOff();
  glyphs->SetColorModeToColorByScalar();
  glyphs->OrientOff();
  glyphs->Update();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(colours->GetName());
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  // Ambient and diffuse adding to one: the face towards the headlight shows the colour.
  actor->GetProperty()->SetAmbient(0.35);
  actor->GetProperty()->SetDiffuse(0.65);
  actor->GetProperty()->SetSpecular(0.0);
  return actor;
}
} // namespace

const std::vector<Rgb>&
branchPalette()
{
  static const std::vector<Rgb> palette{{255, 127, 14},  // orange
                                        {44, 160, 44},   // green
                                        {148, 103, 189}, // purple
                                        {140, 86, 75},   // brown
                                        {227, 119, 194}, // pink
                                        {188, 189, 34},  // olive
                                        {23, 190, 207},  // cyan
                                        {200, 150, 0}};  // ochre
  return palette;
}

Rgb
branchColour(int branch)
{
  if (branch < 0)
    return kJunctionColour;
  const auto& palette = branchPalette();
  return palette[static_cast<std::size_t>(branch) % palette.size()];
}

std::vector<int>
skeletonDegrees(const CurveSkeleton& skeleton)
{
  std::vector<int> degree(skeleton.nodes.size(), 0);
  for (const pcl::Vertices& edge : skeleton.edges)
    if (validEdge(edge, degree.size())) {
      ++degree[static_cast<std::size_t>(edge.vertices[0])];
      ++degree[static_cast<std::size_t>(edge.vertices[1])];
    }
  return degree;
}

vtkSmartPointer<vtkActor>
makeEdgeActor(const CurveSkeleton& skeleton, float line_width)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  auto colours = makeColours("edge_colour");
  const std::vector<int> degree = skeletonDegrees(skeleton);
  for (const pcl::Vertices& edge : skeleton.edges) {
    if (!validEdge(edge, skeleton.nodes.size()))
      continue;
    const auto a = static_cast<std::size_t>(edge.vertices[0]);
    const auto b = static_cast<std::size_t>(edge.vertices[1]);
    if (!isFinite(skeleton.nodes[a]) || !isFinite(skeleton.nodes[b]))
      continue;
    const vtkIdType first = points->InsertNextPoint(skeleton.nodes[a].x, skeleton.nodes[a].y,
                                                    skeleton.nodes[a].z);
    points->InsertNextPoint(skeleton.nodes[b].x, skeleton.nodes[b].y, skeleton.nodes[b].z);
    const vtkIdType ids[2] = {first, first + 1};
    lines->InsertNextCell(2, ids);
    // A junction's own branch is -1: the edge takes the branch of its other end.
    const int branch = degree[a] < 3 ? branchOf(skeleton, a) : branchOf(skeleton, b);
    const bool between_junctions = degree[a] >= 3 && degree[b] >= 3;
    addColour(*colours, between_junctions || branch < 0 ? kJunctionEdgeColour : branchColour(branch));
  }
  if (lines->GetNumberOfCells() == 0)
    return nullptr;
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->SetScalars(colours);
  auto actor = unlitActor(data, true);
  actor->GetProperty()->SetLineWidth(line_width);
  return actor;
}

vtkSmartPointer<vtkActor>
makeNodeActor(const CurveSkeleton& skeleton, float point_size)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> vertices;
  auto colours = makeColours("node_colour");
  for (std::size_t v = 0; v < skeleton.nodes.size(); ++v) {
    const pcl::PointXYZ& p = skeleton.nodes[v];
    if (!isFinite(p))
      continue;
    const vtkIdType id = points->InsertNextPoint(p.x, p.y, p.z);
    vertices->InsertNextCell(1, &id);
    addColour(*colours, branchColour(branchOf(skeleton, v)));
  }
  if (points->GetNumberOfPoints() == 0)
    return nullptr;
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(vertices);
  data->GetPointData()->SetScalars(colours);
  auto actor = unlitActor(data, false);
  actor->GetProperty()->SetPointSize(point_size);
  return actor;
}

vtkSmartPointer<vtkActor>
makeMarkerActor(const CurveSkeleton& skeleton,
                int degree_min,
                int degree_max,
                double radius,
                const Rgb& colour)
{
  vtkNew<vtkPoints> centres;
  vtkNew<vtkFloatArray> radii;
  radii->SetName("marker_radius");
  auto colours = makeColours("marker_colour");
  const std::vector<int> degree = skeletonDegrees(skeleton);
  for (std::size_t v = 0; v < skeleton.nodes.size(); ++v) {
    if (degree[v] < degree_min || degree[v] > degree_max || !isFinite(skeleton.nodes[v]))
      continue;
    centres->InsertNextPoint(skeleton.nodes[v].x, skeleton.nodes[v].y, skeleton.nodes[v].z);
    radii->InsertNextValue(static_cast<float>(radius));
    addColour(*colours, colour);
  }
  if (centres->GetNumberOfPoints() == 0)
    return nullptr;
  return sphereActor(centres, radii, colours);
}

vtkSmartPointer<vtkActor>
makeRadiusActor(const CurveSkeleton& skeleton, double opacity)
{
  vtkNew<vtkPoints> centres;
  vtkNew<vtkFloatArray> radii;
  radii->SetName("node_radius");
  auto colours = makeColours("radius_colour");
  for (std::size_t v = 0; v < skeleton.nodes.size() && v < skeleton.node_radius.size(); ++v) {
    const float r = skeleton.node_radius[v];
    if (!std::isfinite(r) || r <= 0.0f || !isFinite(skeleton.nodes[v]))
      continue;
    centres->InsertNextPoint(skeleton.nodes[v].x, skeleton.nodes[v].y, skeleton.nodes[v].z);
    radii->InsertNextValue(r);
    addColour(*colours, branchColour(branchOf(skeleton, v)));
  }
  if (centres->GetNumberOfPoints() == 0)
    return nullptr;
  auto actor = sphereActor(centres, radii, colours);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

vtkSmartPointer<vtkActor>
makeSampleActor(const pcl::PointCloud<pcl::PointXYZ>& samples,
                const std::vector<SampleLabel>& labels,
                float point_size)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> vertices;
  auto colours = makeColours("sample_colour");
  for (std::size_t i = 0; i < samples.size() && i < labels.size(); ++i) {
    if (labels[i] == SampleLabel::Removed || !isFinite(samples[i]))
      continue;
    const vtkIdType id = points->InsertNextPoint(samples[i].x, samples[i].y, samples[i].z);
    vertices->InsertNextCell(1, &id);
    addColour(*colours, labels[i] == SampleLabel::Branch   ? kBranchColour
                        : labels[i] == SampleLabel::Bridge ? kBridgeColour
                                                           : kNonBranchColour);
  }
  if (points->GetNumberOfPoints() == 0)
    return nullptr;
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(vertices);
  data->GetPointData()->SetScalars(colours);
  auto actor = unlitActor(data, false);
  actor->GetProperty()->SetPointSize(point_size);
  return actor;
}

ViewPose
viewPoseOf(const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  ViewPose pose;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (const pcl::PointXYZ& p : cloud)
    if (isFinite(p)) {
      sum += Eigen::Vector3d(p.x, p.y, p.z);
      ++count;
    }
  if (count < 3)
    return pose;
  pose.centre = sum / static_cast<double>(count);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const pcl::PointXYZ& p : cloud)
    if (isFinite(p)) {
      const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - pose.centre;
      covariance += d * d.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() != Eigen::Success)
    return pose;
  // Eigenvalues ascending: column 0 is the axis of least spread, column 2 of most.
  Eigen::Matrix3d axes = solver.eigenvectors();
  // Eigenvectors come with an arbitrary sign; fix each one so that the picture does not
  // mirror from one build to another: its largest coordinate positive, ties to z, y, x.
  for (int k = 0; k < 3; ++k) {
    int largest = 2;
    for (int c = 1; c >= 0; --c)
      if (std::abs(axes(c, k)) > std::abs(axes(largest, k)) + 1e-9)
        largest = c;
    if (axes(largest, k) < 0.0)
      axes.col(k) = -axes.col(k);
  }
  Eigen::Vector3d up = axes.col(2);
  for (int c = 2; c >= 0; --c)
    if (std::abs(up(c)) > 1e-6) {
      if (up(c) < 0.0)
        up = -up;
      break;
    }
  // Straight along the thinnest axis a cube or a ladder would look flat; about 25 degrees
  // off it (tan = 0.47) the depth shows.
  const Eigen::Vector3d towards = (axes.col(0) + 0.4 * axes.col(1) + 0.25 * axes.col(2)).normalized();
  pose.towards_camera = towards;
  pose.up = (up - up.dot(towards) * towards).normalized();
  return pose;
}

double
boundingDiagonal(const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  bool any = false;
  for (const pcl::PointXYZ& p : cloud)
    if (isFinite(p)) {
      const Eigen::Vector3d q(p.x, p.y, p.z);
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
      any = true;
    }
  return any ? (hi - lo).norm() : 0.0;
}

bool
savePng(vtkRenderWindow& window, const std::string& path, std::string& error)
{
  // vtkPNGWriter reports a failed open only through its error code and VTK's warning
  // output, so the file is opened here first for a clear message.
  if (!std::ofstream(path, std::ios::binary)) {
    error = "cannot write the screenshot " + path;
    return false;
  }
  window.Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(&window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0) {
    std::remove(path.c_str());
    error = "cannot write the screenshot " + path + " (VTK error code " +
            std::to_string(writer->GetErrorCode()) + ")";
    return false;
  }
  return true;
}

} // namespace view
} // namespace l1skeleton
} // namespace pcl
