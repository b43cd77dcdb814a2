/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/io/cloud_formats.h>
#include <pcl_l1skeleton/io/ply_reader.h>
#include <pcl_l1skeleton/io/text_utils.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
bool
readPlyCloud(std::string_view bytes, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error)
{
  cloud.clear();
  std::vector<PlyTable> tables;
  if (!readPly(bytes, {{"vertex", {"x", "y", "z"}}}, tables, error))
    return false;
  const PlyTable& vertices = tables.front();
  if (!vertices.found) {
    error = "no 'vertex' element in the PLY header";
    return false;
  }
  static const char* const names[] = {"x", "y", "z"};
  for (std::size_t k = 0; k < 3; ++k) {
    if (!vertices.has_property[k]) {
      error = std::string("the 'vertex' element has no '") + names[k] + "' property";
      return false;
    }
  }
  cloud.resize(vertices.rows);
  bool dense = true;
  for (std::size_t i = 0; i < vertices.rows; ++i) {
    float xyz[3];
    for (std::size_t k = 0; k < 3; ++k) {
      if (!toFloat(vertices.columns[k][i], xyz[k])) {
        error = "vertex " + std::to_string(i) + ": " + names[k] + " is outside the float range";
        cloud.clear();
        return false;
      }
    }
    cloud[i] = pcl::PointXYZ(xyz[0], xyz[1], xyz[2]);
    dense = dense && std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
  }
  cloud.is_dense = dense;
  return true;
}

bool
writePlyCloud(std::ostream& out, const pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error)
{
  out << "ply\nformat binary_little_endian 1.0\ncomment written by pcl_l1skeleton\n"
      << "element vertex " << cloud.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\nend_header\n";
  // Bytes are laid out explicitly in little endian order, whatever the host's order.
  constexpr std::size_t chunk_points = 1 << 16;
  std::vector<char> buffer;
  buffer.reserve(chunk_points * 12);
  for (std::size_t begin = 0; begin < cloud.size(); begin += chunk_points) {
    buffer.clear();
    const std::size_t end = std::min(cloud.size(), begin + chunk_points);
    for (std::size_t i = begin; i < end; ++i) {
      const float xyz[3] = {cloud[i].x, cloud[i].y, cloud[i].z};
      for (const float value : xyz) {
        std::uint32_t bits;
        std::memcpy(&bits, &value, sizeof(bits));
        for (int byte = 0; byte < 4; ++byte)
          buffer.push_back(static_cast<char>((bits >> (8 * byte)) & 0xffu));
      }
    }
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  }
  if (!out) {
    error = "the stream failed while writing the PLY data";
    return false;
  }
  return true;
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
