/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include "skeleton_messages.h"

#include <pcl/common/point_tests.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace ros1
{
namespace
{
/** \brief True when the edge holds two indices of existing nodes. */
bool
validEdge(const pcl::Vertices& edge, std::size_t nodes)
{
  return edge.vertices.size() == 2 && edge.vertices[0] >= 0 && edge.vertices[1] >= 0 &&
         static_cast<std::size_t>(edge.vertices[0]) < nodes &&
         static_cast<std::size_t>(edge.vertices[1]) < nodes;
}

/** \brief Number of edges at each node; invalid edges are skipped. */
std::vector<int>
nodeDegrees(const CurveSkeleton& skeleton)
{
  std::vector<int> degree(skeleton.nodes.size(), 0);
  for (const pcl::Vertices& edge : skeleton.edges) {
    if (!validEdge(edge, skeleton.nodes.size()))
      continue;
    ++degree[static_cast<std::size_t>(edge.vertices[0])];
    ++degree[static_cast<std::size_t>(edge.vertices[1])];
  }
  return degree;
}

SkeletonNodeType
typeFromDegree(int degree)
{
  if (degree == 0)
    return SkeletonNodeType::Isolated;
  if (degree == 1)
    return SkeletonNodeType::End;
  if (degree == 2)
    return SkeletonNodeType::Interior;
  return SkeletonNodeType::Junction;
}

/** \brief The diagonal of the bounding box of the finite nodes (0 for fewer than two). */
double
nodeDiagonal(const CurveSkeleton& skeleton)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const pcl::PointXYZ& p : skeleton.nodes) {
    if (!pcl::isFinite(p))
      continue;
    const Eigen::Vector3d q = p.getVector3fMap().cast<double>();
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  return (hi.array() >= lo.array()).all() ? (hi - lo).norm() : 0.0;
}

/** \brief size when positive, else ratio * the nodes' diagonal, else 1 (a single node has no
 *  extent, and RViz draws nothing of a zero-sized marker). */
double
markerSize(double size, double ratio, const CurveSkeleton& skeleton)
{
  if (size > 0.0)
    return size;
  const double automatic = ratio * nodeDiagonal(skeleton);
  return automatic > 0.0 ? automatic : 1.0;
}

visualization_msgs::Marker
baseMarker(const std_msgs::Header& header, int id, int type)
{
  visualization_msgs::Marker marker;
  marker.header = header;
  marker.ns = "skeleton";
  marker.id = id;
  marker.type = type;
  marker.action = visualization_msgs::Marker::ADD;
  // Points are in the header's frame: the pose is the identity.
  marker.pose.orientation.w = 1.0;
  return marker;
}

geometry_msgs::Point
toPoint(const pcl::PointXYZ& p)
{
  geometry_msgs::Point q;
  q.x = p.x;
  q.y = p.y;
  q.z = p.z;
  return q;
}

const sensor_msgs::PointField*
findField(const sensor_msgs::PointCloud2& msg, const std::string& name)
{
  for (const sensor_msgs::PointField& field : msg.fields)
    if (field.name == name)
      return &field;
  return nullptr;
}
} // namespace

bool
checkXYZCloud(const sensor_msgs::PointCloud2& msg, std::string& error)
{
  std::ostringstream out;
  for (const char* name : {"x", "y", "z"}) {
    const sensor_msgs::PointField* field = findField(msg, name);
    if (!field) {
      out << "the cloud has no field '" << name << "'";
      break;
    }
    if (field->datatype != sensor_msgs::PointField::FLOAT32 || field->count != 1) {
      out << "field '" << name << "' must be one float32 (datatype "
          << int(sensor_msgs::PointField::FLOAT32) << "), got datatype " << int(field->datatype)
          << " count " << field->count;
      break;
    }
    if (std::uint64_t(field->offset) + 4 > msg.point_step) {
      out << "field '" << name << "' at offset " << field->offset
          << " does not fit in point_step " << msg.point_step;
      break;
    }
  }
  const std::uint64_t points = std::uint64_t(msg.width) * msg.height;
  if (out.tellp() == 0) {
    if (points == 0)
      out << "the cloud has no point (width " << msg.width << ", height " << msg.height << ")";
    else if (std::uint64_t(msg.row_step) < std::uint64_t(msg.width) * msg.point_step)
      out << "row_step " << msg.row_step << " is less than width " << msg.width
          << " * point_step " << msg.point_step;
    else if (msg.data.size() < std::uint64_t(msg.row_step) * msg.height)
      out << "data holds " << msg.data.size() << " bytes, less than row_step " << msg.row_step
          << " * height " << msg.height;
  }
  error = out.str();
  return error.empty();
}

sensor_msgs::PointCloud2
toNodeCloud(const CurveSkeleton& skeleton, const std_msgs::Header& header)
{
  sensor_msgs::PointCloud2 msg;
  msg.header = header;
  sensor_msgs::PointCloud2Modifier modifier(msg);
  // The fields are packed in this order, so the 4-byte ones come first and the point is
  // padded to 24 bytes: every float and int32 of every point is then 4-byte aligned, as the
  // iterators' typed references require (with label before branch, branch sat at 21 i + 17,
  // which UBSan reported as a misaligned reference).
  modifier.setPointCloud2Fields(6,
                                "x", 1, sensor_msgs::PointField::FLOAT32,
                                "y", 1, sensor_msgs::PointField::FLOAT32,
                                "z", 1, sensor_msgs::PointField::FLOAT32,
                                "radius", 1, sensor_msgs::PointField::FLOAT32,
                                "branch", 1, sensor_msgs::PointField::INT32,
                                "label", 1, sensor_msgs::PointField::UINT8);
  msg.point_step = 24;
  const std::size_t n = skeleton.nodes.size();
  modifier.resize(n);
  msg.height = 1;
  msg.width = static_cast<std::uint32_t>(n);
  msg.is_dense = std::all_of(skeleton.nodes.begin(), skeleton.nodes.end(),
                             [](const pcl::PointXYZ& p) { return pcl::isFinite(p); });

  const std::vector<int> degree = nodeDegrees(skeleton);
  const bool has_radius = skeleton.node_radius.size() == n;
  const bool has_type = skeleton.node_type.size() == n;
  const bool has_branch = skeleton.node_branch.size() == n;
  sensor_msgs::PointCloud2Iterator<float> x(msg, "x"), y(msg, "y"), z(msg, "z");
  sensor_msgs::PointCloud2Iterator<float> radius(msg, "radius");
  sensor_msgs::PointCloud2Iterator<std::uint8_t> label(msg, "label");
  sensor_msgs::PointCloud2Iterator<std::int32_t> branch(msg, "branch");
  for (std::size_t i = 0; i < n; ++i, ++x, ++y, ++z, ++radius, ++label, ++branch) {
    *x = skeleton.nodes[i].x;
    *y = skeleton.nodes[i].y;
    *z = skeleton.nodes[i].z;
    *radius = has_radius ? skeleton.node_radius[i] : 0.0f;
    *label = static_cast<std::uint8_t>(has_type ? skeleton.node_type[i] : typeFromDegree(degree[i]));
    *branch = has_branch ? skeleton.node_branch[i] : -1;
  }
  return msg;
}

visualization_msgs::Marker
toEdgeMarker(const CurveSkeleton& skeleton,
             const std_msgs::Header& header,
             const MarkerSizes& sizes)
{
  visualization_msgs::Marker marker =
      baseMarker(header, 0, visualization_msgs::Marker::LINE_LIST);
  // For LINE_LIST only scale.x, the line width, is used.
  marker.scale.x = markerSize(sizes.line_width, 0.005, skeleton);
  marker.color.r = 0.1f;
  marker.color.g = 0.8f;
  marker.color.b = 0.2f;
  marker.color.a = 1.0f;
  marker.points.reserve(2 * skeleton.edges.size());
  for (const pcl::Vertices& edge : skeleton.edges) {
    if (!validEdge(edge, skeleton.nodes.size()))
      continue;
    marker.points.push_back(toPoint(skeleton.nodes[static_cast<std::size_t>(edge.vertices[0])]));
    marker.points.push_back(toPoint(skeleton.nodes[static_cast<std::size_t>(edge.vertices[1])]));
  }
  return marker;
}

visualization_msgs::Marker
toJunctionMarker(const CurveSkeleton& skeleton,
                 const std_msgs::Header& header,
                 const MarkerSizes& sizes)
{
  visualization_msgs::Marker marker =
      baseMarker(header, 1, visualization_msgs::Marker::SPHERE_LIST);
  const double diameter = markerSize(sizes.junction_size, 0.03, skeleton);
  marker.scale.x = marker.scale.y = marker.scale.z = diameter;
  marker.color.r = 0.9f;
  marker.color.g = 0.1f;
  marker.color.b = 0.1f;
  marker.color.a = 1.0f;
  const std::vector<int> degree = nodeDegrees(skeleton);
  for (std::size_t i = 0; i < skeleton.nodes.size(); ++i)
    if (degree[i] >= 3)
      marker.points.push_back(toPoint(skeleton.nodes[i]));
  return marker;
}

} // namespace ros1
} // namespace l1skeleton
} // namespace pcl
