/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/io/cloud_formats.h>
#include <pcl_l1skeleton/io/text_utils.h>

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
namespace
{
enum class LineResult
{
  Point,       //!< three numbers were read
  NonNumeric,  //!< a column is not a number (a header line when it is the first line)
  TooFew,      //!< fewer than three columns
  EmptyColumn, //!< two commas in a row, or a leading comma
  OutOfRange   //!< a number beyond the float range
};

bool
isBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r';
}

/** Reads the first three columns of a line (already stripped of its comment). */
LineResult
parsePointLine(std::string_view line, float xyz[3], std::string_view& bad)
{
  std::size_t i = 0;
  for (int column = 0; column < 3; ++column) {
    while (i < line.size() && isBlank(line[i]))
      ++i;
    if (i == line.size())
      return LineResult::TooFew;
    if (line[i] == ',')
      return LineResult::EmptyColumn;
    const std::size_t begin = i;
    while (i < line.size() && !isBlank(line[i]) && line[i] != ',')
      ++i;
    bad = line.substr(begin, i - begin);
    double value = 0.0;
    if (!parseDouble(bad, value))
      return LineResult::NonNumeric;
    if (!toFloat(value, xyz[column]))
      return LineResult::OutOfRange;
    while (i < line.size() && isBlank(line[i]))
      ++i;
    if (i < line.size() && line[i] == ',')
      ++i; // one comma separates two columns
  }
  return LineResult::Point;
}

} // namespace

bool
readTextCloud(std::string_view bytes, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error)
{
  cloud.clear();
  if (bytes.substr(0, 3) == "\xEF\xBB\xBF")
    bytes.remove_prefix(3); // UTF-8 byte order mark, as spreadsheets write it
  bool seen_content = false;
  bool dense = true;
  std::size_t pos = 0;
  for (std::size_t line_number = 1; pos < bytes.size(); ++line_number) {
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos)
      end = bytes.size();
    std::string_view line = bytes.substr(pos, end - pos);
    pos = end + 1;
    line = line.substr(0, line.find('#'));
    while (!line.empty() && isBlank(line.back()))
      line.remove_suffix(1);
    if (line.find_first_not_of(" \t\r") == std::string_view::npos)
      continue;

    float xyz[3];
    std::string_view bad;
    const LineResult result = parsePointLine(line, xyz, bad);
    const bool first = !seen_content;
    seen_content = true;
    if (result == LineResult::Point) {
      cloud.push_back(pcl::PointXYZ(xyz[0], xyz[1], xyz[2]));
      dense = dense && std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
      continue;
    }
    if (first && result == LineResult::NonNumeric)
      continue; // a header line such as "x y z" or "X,Y,Z,R,G,B"
    const std::string where = "line " + std::to_string(line_number) + ": ";
    switch (result) {
    case LineResult::NonNumeric:
      error = where + "'" + excerpt(bad) + "' is not a number (expected x y z columns)";
      break;
    case LineResult::TooFew:
      error = where + "fewer than 3 columns (expected x y z) in '" + excerpt(line) + "'";
      break;
    case LineResult::EmptyColumn:
      error = where + "empty column in '" + excerpt(line) + "'";
      break;
    default:
      error = where + "'" + excerpt(bad) + "' is outside the float range";
      break;
    }
    cloud.clear();
    return false;
  }
  cloud.is_dense = dense;
  return true;
}

bool
writeTextCloud(std::ostream& out,
               const pcl::PointCloud<pcl::PointXYZ>& cloud,
               char separator,
               bool header_line,
               std::string& error)
{
  std::string text;
  if (header_line) {
    text += 'x';
    text += separator;
    text += 'y';
    text += separator;
    text += "z\n";
  }
  // Written in chunks so that a large cloud does not need its whole text in memory.
  constexpr std::size_t chunk_bytes = 1 << 20;
  for (const pcl::PointXYZ& point : cloud) {
    appendFloat(text, point.x);
    text += separator;
    appendFloat(text, point.y);
    text += separator;
    appendFloat(text, point.z);
    text += '\n';
    if (text.size() >= chunk_bytes) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    }
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) {
    error = "the stream failed while writing the points";
    return false;
  }
  return true;
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
