/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * PCD decoded and written here rather than by PCL io: libpcl_io links VTK, OpenNI, pcap and
 * libusb, whose loading alone costs every run of the tools 15 to 60 ms, for two functions.
 */
#include "pcd_header.h"

#include <pcl_l1skeleton/io/cloud_formats.h>
#include <pcl_l1skeleton/io/lzf_decompress.h>
#include <pcl_l1skeleton/io/text_utils.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <locale>
#include <sstream>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
namespace
{
/** Where the values of one coordinate are in a binary block: the first element of the
 *  field of point i is at base + i * stride. */
struct Column
{
  const pcd::Field* field = nullptr;
  const std::uint8_t* base = nullptr;
  std::size_t stride = 0;
};

bool
readNumber(const std::uint8_t* at, const pcd::Field& field, double& value)
{
#define PCL_L1SKELETON_READ_AS(TYPE)                                                       \
  {                                                                                        \
    TYPE typed;                                                                            \
    std::memcpy(&typed, at, sizeof(TYPE));                                                 \
    value = static_cast<double>(typed);                                                    \
    return true;                                                                           \
  }
  if (field.type == 'F') {
    if (field.size == 4)
      PCL_L1SKELETON_READ_AS(float)
    if (field.size == 8)
      PCL_L1SKELETON_READ_AS(double)
  }
  else if (field.type == 'I') {
    switch (field.size) {
    case 1:
      PCL_L1SKELETON_READ_AS(std::int8_t)
    case 2:
      PCL_L1SKELETON_READ_AS(std::int16_t)
    case 4:
      PCL_L1SKELETON_READ_AS(std::int32_t)
    case 8:
      PCL_L1SKELETON_READ_AS(std::int64_t)
    }
  }
  else {
    switch (field.size) {
    case 1:
      PCL_L1SKELETON_READ_AS(std::uint8_t)
    case 2:
      PCL_L1SKELETON_READ_AS(std::uint16_t)
    case 4:
      PCL_L1SKELETON_READ_AS(std::uint32_t)
    case 8:
      PCL_L1SKELETON_READ_AS(std::uint64_t)
    }
  }
#undef PCL_L1SKELETON_READ_AS
  return false; // parseHeader admits no other type
}

/** The x, y and z fields: the first field of each name, as pcl::fromPCLPointCloud2 takes
 *  the first field that matches. A field of several elements gives its first one (PCL would
 *  match none and leave the coordinate at 0). */
bool
findCoordinates(const pcd::Layout& layout, const pcd::Field* xyz[3], std::string& error)
{
  static const char* const names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    xyz[k] = nullptr;
    for (const pcd::Field& field : layout.fields) {
      if (field.name == names[k]) {
        xyz[k] = &field;
        break;
      }
    }
    if (xyz[k] == nullptr) {
      error = std::string("the PCD has no '") + names[k] + "' field";
      return false;
    }
  }
  return true;
}

bool
isFloat32(const pcd::Field& field)
{
  return field.type == 'F' && field.size == 4;
}

/** Reads the points from binary columns already checked to lie within their block. Float
 *  coordinates are copied bit for bit (NaN payloads included, as PCL does); other types are
 *  converted by value. */
bool
decodeColumns(const Column columns[3], std::size_t points, pcl::PointCloud<pcl::PointXYZ>& cloud,
              std::string& error)
{
  cloud.resize(points);
  for (std::size_t i = 0; i < points; ++i) {
    float values[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint8_t* at = columns[k].base + i * columns[k].stride;
      if (isFloat32(*columns[k].field)) {
        std::memcpy(&values[k], at, sizeof(float));
        continue;
      }
      double value = 0.0;
      if (!readNumber(at, *columns[k].field, value) || !toFloat(value, values[k])) {
        error = "field '" + columns[k].field->name + "' of point " + std::to_string(i) +
                " is outside the float range";
        return false;
      }
    }
    cloud[i] = pcl::PointXYZ(values[0], values[1], values[2]);
  }
  return true;
}

/** DATA binary: the points one after the other, each point_step bytes, its fields at their
 *  offsets, in the byte order of the host that wrote them (PCL copies the memory as it is;
 *  every host PCL runs on is little endian). checkDataSize made sure all points are there. */
bool
decodeBinary(std::string_view bytes, const pcd::Layout& layout, const pcd::Field* const xyz[3],
             pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error)
{
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data()) + layout.data_offset;
  Column columns[3];
  for (int k = 0; k < 3; ++k)
    columns[k] = {xyz[k], data + xyz[k]->offset, static_cast<std::size_t>(layout.point_step)};
  return decodeColumns(columns, static_cast<std::size_t>(layout.points), cloud, error);
}

/** DATA binary_compressed: the compressed and the uncompressed size (4 bytes each), then
 *  LZF data that decompresses to the fields one after the other (all points' values of the
 *  first field, then of the second, ...). checkDataSize made sure that the compressed bytes
 *  are in the file and that the uncompressed size is WIDTH x HEIGHT x the point size, which
 *  bounds the fields' block.
 *
 *  PCL's writers write no padding fields (named "_") in this encoding. PCL's reader leaves
 *  them out of the block but then lays the points out with the wrong point size, and reads
 *  other values than the file holds: such files are refused. */
bool
decodeCompressed(std::string_view bytes, const pcd::Layout& layout,
                 const pcd::Field* const xyz[3], pcl::PointCloud<pcl::PointXYZ>& cloud,
                 std::string& error)
{
  for (const pcd::Field& field : layout.fields)
    if (field.name == "_") {
      error = "PCD: a padding field ('_') in binary_compressed data, which PCL would read "
              "as other values than the file holds";
      return false;
    }
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data()) + layout.data_offset;
  std::uint32_t sizes[2];
  std::memcpy(sizes, data, sizeof(sizes));
  std::vector<std::uint8_t> block(sizes[1]);
  if (!decompressLzf(data + 8, sizes[0], block.data(), block.size())) {
    error = "corrupt PCD: the " + std::to_string(sizes[0]) +
            " bytes of compressed data are not LZF data of " + std::to_string(sizes[1]) +
            " bytes";
    return false;
  }
  Column columns[3];
  std::uint64_t start = 0;
  for (const pcd::Field& field : layout.fields) {
    for (int k = 0; k < 3; ++k)
      if (&field == xyz[k])
        columns[k] = {xyz[k], block.data() + start,
                      static_cast<std::size_t>(field.size * field.count)};
    start += field.size * field.count * layout.points; // at most sizes[1]: no overflow
  }
  return decodeColumns(columns, static_cast<std::size_t>(layout.points), cloud, error);
}

/** One coordinate on a line of DATA ascii, read as the field's type would hold it, so that
 *  a value the field cannot hold is refused rather than wrapped or clipped as PCL does. */
bool
parseAsciiValue(std::string_view token, const pcd::Field& field, float& value)
{
  if (field.type == 'F') {
    if (field.size == 4)
      return parseFloat(token, value);
    double wide = 0.0;
    return parseDouble(token, wide) && toFloat(wide, value);
  }
  const int bits = static_cast<int>(field.size * 8);
  if (field.type == 'I') {
    std::int64_t integer = 0;
    if (!parseInteger(token, integer))
      return false;
    if (bits < 64 && (integer < -(std::int64_t{1} << (bits - 1)) ||
                      integer >= (std::int64_t{1} << (bits - 1))))
      return false;
    value = static_cast<float>(static_cast<double>(integer));
    return true;
  }
  std::uint64_t integer = 0;
  if (!parseInteger(token, integer) || (bits < 64 && integer >> bits != 0))
    return false;
  value = static_cast<float>(static_cast<double>(integer));
  return true;
}

/** DATA ascii: a point per line, its values separated by spaces, tabs or carriage returns.
 *  As in PCL, lines after the last point are not read and empty lines are skipped; unlike
 *  PCL, so are lines of blanks (PCL counts them as points it leaves at 0), and a line with
 *  another number of values than the fields have, which PCL skips with a warning and
 *  leaves at 0, is refused, as is a coordinate that is not a number of its field's type
 *  (PCL reads a bad one as 0 or as its longest numeric prefix). The other fields' values
 *  are counted, not read. */
bool
decodeAscii(std::string_view bytes, const pcd::Layout& layout, const pcd::Field* const xyz[3],
            pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error)
{
  const std::size_t points = static_cast<std::size_t>(layout.points);
  cloud.resize(points);
  std::size_t point = 0;
  std::size_t pos = static_cast<std::size_t>(layout.data_offset);
  std::uint64_t line_number = layout.data_line;
  while (point < points && pos < bytes.size()) {
    ++line_number;
    const std::size_t newline = bytes.find('\n', pos);
    const bool last = newline == std::string_view::npos;
    const std::string_view line = bytes.substr(pos, last ? std::string_view::npos : newline - pos);
    pos = last ? bytes.size() : newline + 1;
    const std::vector<std::string_view> words = splitWords(line);
    if (words.empty())
      continue;
    const auto where = [line_number] { return "PCD line " + std::to_string(line_number) + ": "; };
    if (words.size() != layout.values) {
      error = where() + std::to_string(words.size()) + " values where the fields have " +
              std::to_string(layout.values);
      return false;
    }
    float values[3];
    for (int k = 0; k < 3; ++k) {
      const std::string_view token = words[static_cast<std::size_t>(xyz[k]->token)];
      if (!parseAsciiValue(token, *xyz[k], values[k])) {
        error = where() + "bad '" + xyz[k]->name + "' value '" + excerpt(token) + "' for TYPE " +
                xyz[k]->type + " of SIZE " + std::to_string(xyz[k]->size);
        return false;
      }
    }
    cloud[point++] = pcl::PointXYZ(values[0], values[1], values[2]);
  }
  if (point < points) {
    error = "truncated PCD: the header promises " + std::to_string(points) +
            " points but the ascii data has " + std::to_string(point);
    return false;
  }
  return true;
}

} // namespace

bool
readPcdBuffer(std::string_view bytes, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error)
{
  cloud.clear();
  pcd::Layout layout;
  if (!pcd::parseHeader(bytes, layout, error) || !pcd::checkDataSize(bytes, layout, error))
    return false;
  // An empty cloud (the caller decides), whatever follows DATA: PCL too reads no point, and
  // a compressed block would otherwise be sized from its own header alone.
  if (layout.points == 0)
    return true;
  const pcd::Field* xyz[3];
  if (!findCoordinates(layout, xyz, error))
    return false;
  bool ok = false;
  if (layout.data == "binary")
    ok = decodeBinary(bytes, layout, xyz, cloud, error);
  else if (layout.data == "binary_compressed")
    ok = decodeCompressed(bytes, layout, xyz, cloud, error);
  else
    ok = decodeAscii(bytes, layout, xyz, cloud, error);
  if (!ok) {
    cloud.clear();
    return false;
  }
  cloud.width = static_cast<std::uint32_t>(layout.width);
  cloud.height = static_cast<std::uint32_t>(layout.height);
  cloud.is_dense = true;
  for (const pcl::PointXYZ& point : cloud)
    if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z)) {
      cloud.is_dense = false;
      break;
    }
  return true;
}

bool
writePcdCloud(std::ostream& out, const pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error)
{
  // The header of pcl::PCDWriter::generateHeader<pcl::PointXYZ>, byte for byte: the
  // viewpoint in the stream's default format (6 significant digits), in the C locale.
  std::ostringstream header;
  header.imbue(std::locale::classic());
  header << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n"
            "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
         << cloud.width << "\nHEIGHT " << cloud.height << "\nVIEWPOINT "
         << cloud.sensor_origin_[0] << " " << cloud.sensor_origin_[1] << " "
         << cloud.sensor_origin_[2] << " " << cloud.sensor_orientation_.w() << " "
         << cloud.sensor_orientation_.x() << " " << cloud.sensor_orientation_.y() << " "
         << cloud.sensor_orientation_.z() << "\nPOINTS " << cloud.size() << "\nDATA binary\n";
  const std::string text = header.str();
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  // x, y, z of each point, 12 bytes without PointXYZ's padding, in the host's byte order.
  std::vector<char> data(cloud.size() * 3 * sizeof(float));
  char* at = data.data();
  for (const pcl::PointXYZ& point : cloud) {
    std::memcpy(at, &point.x, sizeof(float));
    std::memcpy(at + sizeof(float), &point.y, sizeof(float));
    std::memcpy(at + 2 * sizeof(float), &point.z, sizeof(float));
    at += 3 * sizeof(float);
  }
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  if (!out) {
    error = "cannot write the binary PCD";
    return false;
  }
  return true;
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
