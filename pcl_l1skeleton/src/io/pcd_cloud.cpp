/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/io/cloud_formats.h>
#include <pcl_l1skeleton/io/text_utils.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
namespace
{
/** What a PCD header promises about the data that follows it. */
struct PcdLayout
{
  std::uint64_t point_step = 0;   //!< bytes per point in the binary encodings
  std::uint64_t values = 0;       //!< numbers per point (sum of the COUNTs)
  std::uint64_t points = 0;       //!< WIDTH x HEIGHT
  std::string data;               //!< ascii, binary or binary_compressed
  std::uint64_t data_offset = 0;  //!< first byte after the DATA line
};

bool
parseCounts(const std::vector<std::string_view>& words,
            std::size_t expected,
            std::vector<std::uint64_t>& values,
            const std::string& keyword,
            std::string& error)
{
  if (words.size() != expected + 1) {
    error = "PCD header: " + keyword + " has " + std::to_string(words.size() - 1) +
            " entries for " + std::to_string(expected) + " FIELDS";
    return false;
  }
  values.clear();
  for (std::size_t i = 1; i < words.size(); ++i) {
    std::uint64_t value = 0;
    if (!parseUnsigned(words[i], value) || value == 0 || value > (1u << 20)) {
      error = "PCD header: bad " + keyword + " entry '" + excerpt(words[i]) + "'";
      return false;
    }
    values.push_back(value);
  }
  return true;
}

/** PCL's header parser does not stop at the DATA line: it goes on reading lines as header
 *  while they are empty, comments or start with one of its keywords (it compares prefixes:
 *  "FIELDSx" is FIELDS). A keyword there, in ASCII data or in the first bytes of binary
 *  data, would give PCL another layout than the one checked here; a FIELDS or COLUMNS line
 *  without names even makes PCL 1.13 read past its (empty) field list
 *  (pcl::getFieldsList). Such files are refused. */
bool
checkNoHeaderAfterData(std::string_view bytes, std::size_t pos, std::string& error)
{
  static const char* const keywords[] = {"VERSION", "FIELDS", "COLUMNS",   "SIZE",
                                         "TYPE",    "COUNT",  "WIDTH",     "HEIGHT",
                                         "POINTS",  "DATA",   "VIEWPOINT"};
  // PCL trims with the C locale's isspace and reads the first word with operator>>.
  constexpr std::string_view blanks = " \t\r\n\v\f";
  while (pos < bytes.size()) {
    const std::size_t newline = bytes.find('\n', pos);
    const std::string_view line =
        bytes.substr(pos, newline == std::string_view::npos ? std::string_view::npos : newline - pos);
    pos = newline == std::string_view::npos ? bytes.size() : newline + 1;
    if (line.empty())
      continue; // PCL skips it and reads on
    const std::size_t begin = line.find_first_not_of(blanks);
    if (begin == std::string_view::npos)
      return true; // a blank line: PCL stops here
    const std::string_view rest = line.substr(begin);
    if (rest.front() == '#')
      continue; // a comment: PCL skips it and reads on
    for (const char* keyword : keywords)
      if (rest.substr(0, std::strlen(keyword)) == keyword) {
        error = "PCD: a '" + std::string(keyword) + "' line follows the DATA line, which PCL would "
                "read as header";
        return false;
      }
    return true; // data: PCL stops here
  }
  return true;
}

/** Parses the header the way PCL does, but checks every count: PCL sizes its buffers from
 *  the header alone and maps the file, so a corrupt header could make it allocate without
 *  bound or read past the end of the file. */
bool
parsePcdHeader(std::string_view bytes, PcdLayout& layout, std::string& error)
{
  std::size_t fields = 0;
  std::vector<std::uint64_t> sizes, counts;
  std::vector<char> types;
  std::uint64_t width = 0, height = 1, points = 0;
  bool has_width = false, has_points = false;
  std::vector<std::string> seen;
  std::size_t pos = 0;
  for (std::size_t line_number = 1;; ++line_number) {
    const std::size_t newline = bytes.find('\n', pos);
    if (newline == std::string_view::npos) {
      error = "PCD header: no DATA line";
      return false;
    }
    const std::string_view line = bytes.substr(pos, newline - pos);
    const std::vector<std::string_view> words = splitWords(line);
    pos = newline + 1;
    const std::string where = "PCD header line " + std::to_string(line_number) + ": ";
    if (line.empty())
      continue;
    // PCL skips empty lines but ends its header at a line of blanks ("\r" included), and
    // would then read the file without fields.
    if (words.empty()) {
      error = where + "a line of blanks before the DATA line";
      return false;
    }
    if (words.front().front() == '#')
      continue;
    const std::string keyword(words.front());
    if (keyword == "VERSION" || keyword == "VIEWPOINT")
      continue;
    // PCL keeps the SIZE and TYPE of a first FIELDS line when a second one changes the
    // number of fields, and then indexes them past their end: each keyword once.
    const std::string once = keyword == "COLUMNS" ? "FIELDS" : keyword;
    if (std::find(seen.begin(), seen.end(), once) != seen.end()) {
      error = where + keyword + " appears twice";
      return false;
    }
    seen.push_back(once);
    if (keyword == "FIELDS" || keyword == "COLUMNS") {
      fields = words.size() - 1;
      if (fields == 0) {
        error = where + "FIELDS is empty";
        return false;
      }
      sizes.assign(fields, 4);
      types.assign(fields, 'F');
      counts.assign(fields, 1);
    }
    else if (keyword == "SIZE") {
      if (!parseCounts(words, fields, sizes, keyword, error))
        return false;
    }
    else if (keyword == "COUNT") {
      if (!parseCounts(words, fields, counts, keyword, error))
        return false;
    }
    else if (keyword == "TYPE") {
      if (words.size() != fields + 1) {
        error = where + "TYPE does not have one entry per field";
        return false;
      }
      for (std::size_t i = 0; i < fields; ++i) {
        const std::string_view type = words[i + 1];
        if (type.size() != 1 || (type[0] != 'F' && type[0] != 'I' && type[0] != 'U')) {
          error = where + "unknown TYPE '" + excerpt(type) + "'";
          return false;
        }
        types[i] = type[0];
      }
    }
    else if (keyword == "WIDTH" || keyword == "HEIGHT" || keyword == "POINTS") {
      std::uint64_t value = 0;
      if (words.size() != 2 || !parseUnsigned(words[1], value) || value > 0xffffffffu) {
        error = where + "bad " + keyword + " value";
        return false;
      }
      if (keyword == "WIDTH") {
        width = value;
        has_width = true;
      }
      else if (keyword == "HEIGHT")
        height = value;
      else {
        points = value;
        has_points = true;
      }
    }
    else if (keyword == "DATA") {
      if (words.size() != 2 ||
          (words[1] != "ascii" && words[1] != "binary" && words[1] != "binary_compressed")) {
        error = where + "DATA must be ascii, binary or binary_compressed";
        return false;
      }
      layout.data = std::string(words[1]);
      layout.data_offset = pos;
      if (!checkNoHeaderAfterData(bytes, pos, error))
        return false;
      break;
    }
    else {
      error = where + "unknown keyword '" + excerpt(keyword) + "'";
      return false;
    }
  }
  if (fields == 0) {
    error = "PCD header: no FIELDS line";
    return false;
  }
  for (std::size_t i = 0; i < fields; ++i) {
    const std::uint64_t size = sizes[i];
    const bool valid = types[i] == 'F' ? (size == 4 || size == 8)
                                       : (size == 1 || size == 2 || size == 4 || size == 8);
    if (!valid) {
      error = "PCD header: field " + std::to_string(i) + " has TYPE " + types[i] + " of SIZE " +
              std::to_string(size);
      return false;
    }
    layout.point_step += size * counts[i]; // both bounded by 2^20: no overflow
    layout.values += counts[i];
  }
  if (!has_width)
    width = has_points ? points : 0;
  layout.points = width * height; // both < 2^32: no overflow
  if (has_points && points != layout.points) {
    error = "PCD header: WIDTH x HEIGHT (" + std::to_string(layout.points) +
            ") differs from POINTS (" + std::to_string(points) + ")";
    return false;
  }
  return true;
}

/** The data must be able to hold what the header promises. */
bool
checkPcdDataSize(std::string_view header_bytes,
                 std::uint64_t file_size,
                 const PcdLayout& layout,
                 std::string& error)
{
  // PCL sizes its buffer with 32-bit arithmetic: larger data would wrap around.
  if (layout.points > 0xffffffffu / layout.point_step) {
    error = "PCD too large: " + std::to_string(layout.points) + " points of " +
            std::to_string(layout.point_step) + " bytes exceed the 4 GiB that PCL reads";
    return false;
  }
  const std::uint64_t data_size = file_size - layout.data_offset;
  const std::string promise = std::to_string(layout.points) + " points of " +
                              std::to_string(layout.point_step) + " bytes";
  if (layout.data == "binary") {
    if (layout.points > data_size / layout.point_step) {
      error = "truncated PCD: the header promises " + promise + " but only " +
              std::to_string(data_size) + " bytes of data follow";
      return false;
    }
  }
  else if (layout.data == "binary_compressed") {
    if (layout.points == 0)
      return true;
    if (data_size < 8 || header_bytes.size() < layout.data_offset + 8) {
      error = "truncated PCD: no compressed data sizes after the header";
      return false;
    }
    std::uint32_t sizes[2];
    std::memcpy(sizes, header_bytes.data() + layout.data_offset, sizeof(sizes));
    const std::uint64_t compressed = sizes[0], uncompressed = sizes[1];
    // LZF expands at most 264 bytes from a 3-byte back reference: bound the ratio by 100.
    if (compressed > data_size - 8 || uncompressed != layout.points * layout.point_step ||
        uncompressed > 100 * compressed + 100) {
      error = "corrupt PCD: compressed data of " + std::to_string(compressed) +
              " bytes (" + std::to_string(data_size - 8) + " present) cannot hold " + promise;
      return false;
    }
  }
  else if (layout.points > 0 && layout.points > (data_size + 1) / (2 * layout.values)) {
    // ascii: every value is at least one character followed by a blank.
    error = "truncated PCD: the header promises " + std::to_string(layout.points) +
            " points of " + std::to_string(layout.values) + " values but only " +
            std::to_string(data_size) + " bytes of text follow";
    return false;
  }
  return true;
}

bool
readNumber(const std::uint8_t* at, std::uint8_t datatype, double& value)
{
  switch (datatype) {
#define PCL_L1SKELETON_READ_AS(TYPE)                                                       \
  {                                                                                        \
    TYPE typed;                                                                            \
    std::memcpy(&typed, at, sizeof(TYPE));                                                 \
    value = static_cast<double>(typed);                                                    \
    return true;                                                                           \
  }
  case pcl::PCLPointField::INT8:
    PCL_L1SKELETON_READ_AS(std::int8_t)
  case pcl::PCLPointField::UINT8:
    PCL_L1SKELETON_READ_AS(std::uint8_t)
  case pcl::PCLPointField::INT16:
    PCL_L1SKELETON_READ_AS(std::int16_t)
  case pcl::PCLPointField::UINT16:
    PCL_L1SKELETON_READ_AS(std::uint16_t)
  case pcl::PCLPointField::INT32:
    PCL_L1SKELETON_READ_AS(std::int32_t)
  case pcl::PCLPointField::UINT32:
    PCL_L1SKELETON_READ_AS(std::uint32_t)
  case pcl::PCLPointField::INT64:
    PCL_L1SKELETON_READ_AS(std::int64_t)
  case pcl::PCLPointField::UINT64:
    PCL_L1SKELETON_READ_AS(std::uint64_t)
  case pcl::PCLPointField::FLOAT32:
    PCL_L1SKELETON_READ_AS(float)
  case pcl::PCLPointField::FLOAT64:
    PCL_L1SKELETON_READ_AS(double)
#undef PCL_L1SKELETON_READ_AS
  default:
    return false;
  }
}

/** pcl::fromPCLPointCloud2 only maps float x, y, z fields to PointXYZ; files with double
 *  or integer coordinates are converted here, value by value. */
bool
convertNumericFields(const pcl::PCLPointCloud2& blob,
                     const pcl::PCLPointField* const xyz[3],
                     pcl::PointCloud<pcl::PointXYZ>& cloud,
                     std::string& error)
{
  const std::size_t points = static_cast<std::size_t>(blob.width) * blob.height;
  cloud.resize(points);
  bool dense = true;
  for (std::size_t i = 0; i < points; ++i) {
    const std::uint8_t* point = blob.data.data() + i * blob.point_step;
    float values[3];
    for (int k = 0; k < 3; ++k) {
      double value = 0.0;
      if (!readNumber(point + xyz[k]->offset, xyz[k]->datatype, value) ||
          !toFloat(value, values[k])) {
        error = "field '" + xyz[k]->name + "' of point " + std::to_string(i) +
                " has an unsupported type or is outside the float range";
        return false;
      }
    }
    cloud[i] = pcl::PointXYZ(values[0], values[1], values[2]);
    dense = dense && std::isfinite(values[0]) && std::isfinite(values[1]) &&
            std::isfinite(values[2]);
  }
  cloud.width = blob.width;
  cloud.height = blob.height;
  cloud.is_dense = dense;
  return true;
}

std::size_t
fieldTypeSize(std::uint8_t datatype)
{
  switch (datatype) {
  case pcl::PCLPointField::INT8:
  case pcl::PCLPointField::UINT8:
    return 1;
  case pcl::PCLPointField::INT16:
  case pcl::PCLPointField::UINT16:
    return 2;
  case pcl::PCLPointField::INT32:
  case pcl::PCLPointField::UINT32:
  case pcl::PCLPointField::FLOAT32:
    return 4;
  case pcl::PCLPointField::INT64:
  case pcl::PCLPointField::UINT64:
  case pcl::PCLPointField::FLOAT64:
    return 8;
  default:
    return 0;
  }
}

} // namespace

bool
readPcdCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error)
{
  cloud.clear();
  std::error_code ec;
  const std::uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) {
    error = "cannot get the file size: " + ec.message();
    return false;
  }
  // The header is short; the compressed sizes right after it are read from the same bytes.
  constexpr std::uint64_t max_header_bytes = 1 << 20;
  std::string head(static_cast<std::size_t>(std::min(file_size, max_header_bytes)), '\0');
  std::ifstream in(path, std::ios::binary);
  if (!in || !in.read(&head[0], static_cast<std::streamsize>(head.size()))) {
    error = "cannot read the file";
    return false;
  }
  PcdLayout layout;
  if (!parsePcdHeader(head, layout, error) || !checkPcdDataSize(head, file_size, layout, error))
    return false;
  // An empty cloud (the caller decides). PCL would still decode whatever follows DATA, and
  // size its buffer from the compressed data's own header: a 200-byte file could make it
  // allocate 4 GiB.
  if (layout.points == 0)
    return true;

  pcl::PCLPointCloud2 blob;
  try {
    if (pcl::io::loadPCDFile(path, blob) < 0) {
      error = "PCL could not read the PCD data (see PCL's message above)";
      return false;
    }
  }
  catch (const std::exception& e) {
    error = std::string("PCL could not read the PCD data: ") + e.what();
    return false;
  }
  const std::size_t points = static_cast<std::size_t>(blob.width) * blob.height;
  if (points == 0)
    return true; // empty (the caller decides); fromPCLPointCloud2 would index an empty cloud
  if (blob.data.size() < points * blob.point_step) {
    error = "PCL returned less data than the header promises";
    return false;
  }
  const pcl::PCLPointField* xyz[3] = {nullptr, nullptr, nullptr};
  static const char* const names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    for (const pcl::PCLPointField& field : blob.fields) {
      if (field.name == names[k])
        xyz[k] = &field;
    }
    if (xyz[k] == nullptr) {
      error = std::string("the PCD has no '") + names[k] + "' field";
      return false;
    }
    const std::size_t size = fieldTypeSize(xyz[k]->datatype);
    if (size == 0 || xyz[k]->count < 1 || xyz[k]->offset + size > blob.point_step) {
      error = std::string("the '") + names[k] + "' field has an unsupported type or layout";
      return false;
    }
  }
  const bool all_float = xyz[0]->datatype == pcl::PCLPointField::FLOAT32 &&
                         xyz[1]->datatype == pcl::PCLPointField::FLOAT32 &&
                         xyz[2]->datatype == pcl::PCLPointField::FLOAT32;
  if (!all_float)
    return convertNumericFields(blob, xyz, cloud, error);
  try {
    pcl::fromPCLPointCloud2(blob, cloud);
  }
  catch (const std::exception& e) {
    error = std::string("PCL could not convert the PCD data: ") + e.what();
    cloud.clear();
    return false;
  }
  return true;
}

bool
writePcdCloud(const std::string& path,
              const pcl::PointCloud<pcl::PointXYZ>& cloud,
              std::string& error)
{
  try {
    if (pcl::io::savePCDFileBinary(path, cloud) < 0) {
      error = "PCL could not write the binary PCD '" + path + "'";
      return false;
    }
  }
  catch (const std::exception& e) {
    error = std::string("PCL could not write the binary PCD: ") + e.what();
    return false;
  }
  return true;
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
