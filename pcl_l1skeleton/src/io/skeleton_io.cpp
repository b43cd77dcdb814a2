/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/io/atomic_file.h>
#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/file_bytes.h>
#include <pcl_l1skeleton/io/ply_reader.h>
#include <pcl_l1skeleton/io/skeleton_io.h>
#include <pcl_l1skeleton/io/text_utils.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
namespace
{
SkeletonNodeType
typeFromDegree(std::size_t degree)
{
  switch (degree) {
  case 0:
    return SkeletonNodeType::Isolated;
  case 1:
    return SkeletonNodeType::End;
  case 2:
    return SkeletonNodeType::Interior;
  default:
    return SkeletonNodeType::Junction;
  }
}

/** Degrees of the nodes; the edges must have been validated. */
std::vector<std::size_t>
nodeDegrees(const CurveSkeleton& skeleton)
{
  std::vector<std::size_t> degree(skeleton.nodes.size(), 0);
  for (const pcl::Vertices& edge : skeleton.edges) {
    ++degree[static_cast<std::size_t>(edge.vertices[0])];
    ++degree[static_cast<std::size_t>(edge.vertices[1])];
  }
  return degree;
}

bool
validateSkeleton(const CurveSkeleton& skeleton, std::string& error)
{
  const std::size_t nodes = skeleton.nodes.size();
  if (nodes == 0) {
    error = "the skeleton has no node";
    return false;
  }
  if (nodes > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    error = "too many nodes for int indices";
    return false;
  }
  for (std::size_t e = 0; e < skeleton.edges.size(); ++e) {
    const pcl::Indices& v = skeleton.edges[e].vertices;
    const bool valid = v.size() == 2 && v[0] >= 0 && v[1] >= 0 &&
                       static_cast<std::size_t>(v[0]) < nodes &&
                       static_cast<std::size_t>(v[1]) < nodes && v[0] != v[1];
    if (!valid) {
      error = "edge " + std::to_string(e) + " does not join two distinct nodes among the " +
              std::to_string(nodes);
      return false;
    }
  }
  const auto check_size = [&](std::size_t size, const char* name) {
    if (size != 0 && size != nodes) {
      error = std::string(name) + " has " + std::to_string(size) + " entries for " +
              std::to_string(nodes) + " nodes";
      return false;
    }
    return true;
  };
  if (!check_size(skeleton.node_radius.size(), "node_radius") ||
      !check_size(skeleton.node_type.size(), "node_type") ||
      !check_size(skeleton.node_branch.size(), "node_branch"))
    return false;
  for (std::size_t i = 0; i < skeleton.node_type.size(); ++i) {
    if (static_cast<int>(skeleton.node_type[i]) > static_cast<int>(SkeletonNodeType::Junction)) {
      error = "node_type of node " + std::to_string(i) + " is not a SkeletonNodeType";
      return false;
    }
  }
  return true;
}

std::string
skeletonToPly(const CurveSkeleton& skeleton)
{
  const std::vector<std::size_t> degree = nodeDegrees(skeleton);
  std::string text = "ply\nformat ascii 1.0\n"
                     "comment pcl_l1skeleton curve skeleton (L1-medial skeleton)\n"
                     "comment label: 0 isolated, 1 end, 2 interior, 3 junction; "
                     "branch: -1 for junctions\n";
  text += "element vertex " + std::to_string(skeleton.nodes.size()) + "\n";
  text += "property float x\nproperty float y\nproperty float z\nproperty float radius\n"
          "property uchar label\nproperty int branch\n";
  text += "element edge " + std::to_string(skeleton.edges.size()) + "\n";
  text += "property int vertex1\nproperty int vertex2\nend_header\n";
  for (std::size_t i = 0; i < skeleton.nodes.size(); ++i) {
    const pcl::PointXYZ& p = skeleton.nodes[i];
    const float radius = skeleton.node_radius.empty() ? 0.0f : skeleton.node_radius[i];
    const SkeletonNodeType type =
        skeleton.node_type.empty() ? typeFromDegree(degree[i]) : skeleton.node_type[i];
    const int branch = skeleton.node_branch.empty() ? -1 : skeleton.node_branch[i];
    for (const float value : {p.x, p.y, p.z, radius}) {
      appendFloat(text, value);
      text += ' ';
    }
    appendInt(text, static_cast<int>(type));
    text += ' ';
    appendInt(text, branch);
    text += '\n';
  }
  for (const pcl::Vertices& edge : skeleton.edges) {
    appendInt(text, edge.vertices[0]);
    text += ' ';
    appendInt(text, edge.vertices[1]);
    text += '\n';
  }
  return text;
}

std::string
skeletonToObj(const CurveSkeleton& skeleton)
{
  std::string text = "# pcl_l1skeleton curve skeleton (L1-medial skeleton): " +
                     std::to_string(skeleton.nodes.size()) + " nodes, " +
                     std::to_string(skeleton.edges.size()) + " edges\n";
  for (const pcl::PointXYZ& p : skeleton.nodes) {
    text += 'v';
    for (const float value : {p.x, p.y, p.z}) {
      text += ' ';
      appendFloat(text, value);
    }
    text += '\n';
  }
  for (const pcl::Vertices& edge : skeleton.edges) {
    text += "l ";
    appendInt(text, static_cast<long long>(edge.vertices[0]) + 1); // OBJ indices are 1-based
    text += ' ';
    appendInt(text, static_cast<long long>(edge.vertices[1]) + 1);
    text += '\n';
  }
  return text;
}

/** An integer stored in a PLY column (which holds exact doubles) within [low, high]. */
bool
integerIn(double value, long long low, long long high, long long& result)
{
  if (!(value >= static_cast<double>(low) && value <= static_cast<double>(high)) ||
      value != std::floor(value))
    return false;
  result = static_cast<long long>(value);
  return true;
}

} // namespace

bool
writeSkeleton(const std::string& path, const CurveSkeleton& skeleton, std::string& error)
{
  const std::string extension = extensionOf(path);
  if (extension != ".ply" && extension != ".obj" && extension != ".pcd") {
    error = path + ": unknown skeleton extension '" + extension +
            "' (expected .ply, .obj or .pcd)";
    return false;
  }
  if (!validateSkeleton(skeleton, error)) {
    error = path + ": invalid skeleton, nothing written: " + error;
    return false;
  }
  if (extension == ".pcd")
    return writePointCloud(path, skeleton.nodes, error);
  const std::string text =
      extension == ".ply" ? skeletonToPly(skeleton) : skeletonToObj(skeleton);
  return writeStreamAtomically(
      path,
      [&text](std::ostream& out, std::string& write_error) {
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        if (!out)
          write_error = "the stream failed";
        return static_cast<bool>(out);
      },
      error);
}

bool
readSkeletonPLY(const std::string& path, CurveSkeleton& skeleton, std::string& error)
{
  skeleton.clear();
  std::string bytes;
  if (!readFileBytes(path, bytes, error))
    return false;
  const std::vector<PlyRequest> requests = {
      {"vertex", {"x", "y", "z", "radius", "label", "branch"}},
      {"edge", {"vertex1", "vertex2"}}};
  std::vector<PlyTable> tables;
  if (!readPly(bytes, requests, tables, error)) {
    error = path + ": " + error;
    return false;
  }
  const PlyTable& vertices = tables[0];
  const PlyTable& edges = tables[1];
  if (!vertices.found || !vertices.has_property[0] || !vertices.has_property[1] ||
      !vertices.has_property[2]) {
    error = path + ": no 'vertex' element with x, y, z properties";
    return false;
  }
  const std::size_t nodes = vertices.rows;
  if (nodes == 0 || nodes > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    error = path + ": the file contains " + (nodes == 0 ? "no node" : "too many nodes");
    return false;
  }
  const auto fail = [&](const std::string& what, std::size_t index) {
    error = path + ": " + what + " " + std::to_string(index);
    skeleton.clear();
    return false;
  };

  skeleton.nodes.resize(nodes);
  skeleton.node_radius.assign(nodes, 0.0f);
  for (std::size_t i = 0; i < nodes; ++i) {
    float xyz[3];
    for (std::size_t k = 0; k < 3; ++k) {
      if (!toFloat(vertices.columns[k][i], xyz[k]))
        return fail("coordinate outside the float range at vertex", i);
    }
    skeleton.nodes[i] = pcl::PointXYZ(xyz[0], xyz[1], xyz[2]);
    if (vertices.has_property[3] && !toFloat(vertices.columns[3][i], skeleton.node_radius[i]))
      return fail("radius outside the float range at vertex", i);
  }

  if (edges.found && edges.rows > 0) {
    if (!edges.has_property[0] || !edges.has_property[1]) {
      error = path + ": the 'edge' element has no vertex1 and vertex2 properties";
      skeleton.clear();
      return false;
    }
    skeleton.edges.resize(edges.rows);
    for (std::size_t e = 0; e < edges.rows; ++e) {
      long long a = 0, b = 0;
      const long long last = static_cast<long long>(nodes) - 1;
      if (!integerIn(edges.columns[0][e], 0, last, a) ||
          !integerIn(edges.columns[1][e], 0, last, b) || a == b)
        return fail("edge does not join two distinct existing nodes: edge", e);
      skeleton.edges[e].vertices = {static_cast<pcl::index_t>(a), static_cast<pcl::index_t>(b)};
    }
  }

  if (vertices.has_property[4]) {
    skeleton.node_type.resize(nodes);
    for (std::size_t i = 0; i < nodes; ++i) {
      long long label = 0;
      if (!integerIn(vertices.columns[4][i], 0, static_cast<long long>(SkeletonNodeType::Junction),
                     label))
        return fail("label is not a SkeletonNodeType (0 to 3) at vertex", i);
      skeleton.node_type[i] = static_cast<SkeletonNodeType>(label);
    }
  }
  else {
    const std::vector<std::size_t> degree = nodeDegrees(skeleton);
    skeleton.node_type.resize(nodes);
    std::transform(degree.begin(), degree.end(), skeleton.node_type.begin(), typeFromDegree);
  }

  skeleton.node_branch.assign(nodes, -1);
  int max_branch = -1;
  if (vertices.has_property[5]) {
    for (std::size_t i = 0; i < nodes; ++i) {
      long long branch = 0;
      if (!integerIn(vertices.columns[5][i], -1, std::numeric_limits<int>::max() - 1, branch))
        return fail("branch is not an integer >= -1 at vertex", i);
      skeleton.node_branch[i] = static_cast<int>(branch);
      max_branch = std::max(max_branch, skeleton.node_branch[i]);
    }
  }
  skeleton.num_branches = max_branch + 1;
  return true;
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
