/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * What pcl_l1_skeleton_view draws: the colours, the VTK actors of a skeleton graph and of
 * the contraction samples, the camera pose and the PNG writer.
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <vtkActor.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkRenderWindow;

namespace pcl
{
namespace l1skeleton
{
namespace view
{
/** \brief An 8-bit RGB colour. */
using Rgb = std::array<unsigned char, 3>;

// The colours of the pictures. docs/quality.md lists them and the screenshot test looks for
// them, so they are part of the tool's contract. Lines and points are drawn unlit, so they
// appear in exactly these colours; lit spheres reach them where they face the camera.
constexpr Rgb kBackgroundColour{255, 255, 255};
constexpr Rgb kCloudColour{150, 150, 150};
constexpr Rgb kJunctionColour{220, 20, 20};
constexpr Rgb kEndColour{20, 60, 220};
/** \brief Edges between two junctions belong to no branch. */
constexpr Rgb kJunctionEdgeColour{60, 60, 60};
/** \brief The paper's colours of the contraction samples (Figs. 3, 4 and 6). */
constexpr Rgb kNonBranchColour{220, 20, 20};
constexpr Rgb kBranchColour{20, 170, 20};
constexpr Rgb kBridgeColour{20, 60, 220};

/** \brief The branch palette: eight colours far from the marker red and blue, from grey and
 *  from the white background. */
const std::vector<Rgb>&
branchPalette();

/** \brief Colour of a branch id: the palette, cycled; kJunctionColour for -1 (junctions). */
Rgb
branchColour(int branch);

/** \brief Node degrees from the edges (edges with invalid indices are skipped). */
std::vector<int>
skeletonDegrees(const CurveSkeleton& skeleton);

/** \brief The edges as unlit lines, each coloured by its branch (the branch of an end that
 *  is not a junction; kJunctionEdgeColour between two junctions).
 * \param[in] skeleton the graph
 * \param[in] line_width in pixels
 * \return the actor; null when there is no valid edge */
vtkSmartPointer<vtkActor>
makeEdgeActor(const CurveSkeleton& skeleton, float line_width);

/** \brief The nodes as unlit points coloured by branch (junctions red).
 * \param[in] skeleton the graph
 * \param[in] point_size in pixels
 * \return the actor; null when there is no node */
vtkSmartPointer<vtkActor>
makeNodeActor(const CurveSkeleton& skeleton, float point_size);

/** \brief A lit sphere of one radius and colour at every node whose degree is in
 *  [degree_min, degree_max].
 * \param[in] skeleton the graph
 * \param[in] degree_min smallest degree marked
 * \param[in] degree_max largest degree marked
 * \param[in] radius sphere radius, in cloud units
 * \param[in] colour the colour
 * \return the actor; null when no node is marked */
vtkSmartPointer<vtkActor>
makeMarkerActor(const CurveSkeleton& skeleton,
                int degree_min,
                int degree_max,
                double radius,
                const Rgb& colour);

/** \brief A translucent sphere of radius node_radius at every node with a finite positive
 *  radius, coloured by branch.
 * \param[in] skeleton the graph
 * \param[in] opacity in (0, 1]
 * \return the actor; null when no node has a radius */
vtkSmartPointer<vtkActor>
makeRadiusActor(const CurveSkeleton& skeleton, double opacity);

/** \brief Contraction samples as unlit points coloured by label (non-branch red, branch
 *  green, bridge blue); removed samples are left out.
 * \param[in] samples positions
 * \param[in] labels one per sample (samples beyond labels.size() are left out)
 * \param[in] point_size in pixels
 * \return the actor; null when no sample is shown */
vtkSmartPointer<vtkActor>
makeSampleActor(const pcl::PointCloud<pcl::PointXYZ>& samples,
                const std::vector<SampleLabel>& labels,
                float point_size);

/** \brief Camera direction and up vector that show a cloud at its widest. */
struct ViewPose
{
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(); //!< centroid of the finite points
  Eigen::Vector3d towards_camera = Eigen::Vector3d::UnitZ(); //!< unit, centre to camera
  Eigen::Vector3d up = Eigen::Vector3d::UnitY(); //!< unit, orthogonal to towards_camera
};

/** \brief The pose from the principal axes of the finite points: the camera looks along
 *  the axis of least spread, tilted by about 25 degrees towards the other two so that depth
 *  shows, with the axis of most spread up (its sign chosen towards +z, else +y, else +x).
 *  Deterministic; the default pose for fewer than three finite points. */
ViewPose
viewPoseOf(const pcl::PointCloud<pcl::PointXYZ>& cloud);

/** \brief Length of the bounding-box diagonal of the finite points (0 when none). */
double
boundingDiagonal(const pcl::PointCloud<pcl::PointXYZ>& cloud);

/** \brief Render the window and write what it shows as an RGB PNG.
 * \param[in] window the render window (off-screen or not)
 * \param[in] path the PNG file
 * \param[out] error the file and the problem, when false is returned
 * \return true when the file was written */
bool
savePng(vtkRenderWindow& window, const std::string& path, std::string& error);

} // namespace view
} // namespace l1skeleton
} // namespace pcl
