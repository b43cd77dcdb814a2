/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include "pcd_header.h"

#include <pcl_l1skeleton/io/text_utils.h>

#include <algorithm>
#include <cstring>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
namespace pcd
{
namespace
{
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
 *  data, would give PCL another layout than the one read here, so that PCL and this
 *  library would read two different clouds from one file (and a FIELDS or COLUMNS line
 *  without names makes PCL 1.13 read past its empty field list, pcl::getFieldsList). Such
 *  files are refused. */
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

} // namespace

// The header is read the way PCL reads it, so that both read the same cloud from a file,
// but every count is checked, and whatever PCL would read in another way than it writes
// (repeated keywords, a line of blanks, keywords after DATA) is refused.
bool
parseHeader(std::string_view bytes, Layout& layout, std::string& error)
{
  layout = Layout();
  std::size_t fields = 0;
  std::vector<std::string> names;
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
      names.assign(words.begin() + 1, words.end());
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
      layout.data_line = line_number;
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
    Field field;
    field.name = names[i];
    field.size = size;
    field.type = types[i];
    field.count = counts[i];
    field.offset = layout.point_step;
    field.token = layout.values;
    layout.fields.push_back(field);
    layout.point_step += size * counts[i]; // both bounded by 2^20: no overflow
    layout.values += counts[i];
  }
  if (!has_width)
    width = has_points ? points : 0;
  layout.width = width;
  layout.height = height;
  layout.points = width * height; // both < 2^32: no overflow
  if (has_points && points != layout.points) {
    error = "PCD header: WIDTH x HEIGHT (" + std::to_string(layout.points) +
            ") differs from POINTS (" + std::to_string(points) + ")";
    return false;
  }
  return true;
}

bool
checkDataSize(std::string_view bytes, const Layout& layout, std::string& error)
{
  // PCL sizes its buffer with 32-bit arithmetic and cannot read more: files larger than
  // that are not PCD files that anyone could have read.
  if (layout.points > 0xffffffffu / layout.point_step) {
    error = "PCD too large: " + std::to_string(layout.points) + " points of " +
            std::to_string(layout.point_step) + " bytes exceed the 4 GiB that PCL reads";
    return false;
  }
  const std::uint64_t data_size = bytes.size() - layout.data_offset;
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
    if (data_size < 8) {
      error = "truncated PCD: no compressed data sizes after the header";
      return false;
    }
    std::uint32_t sizes[2];
    std::memcpy(sizes, bytes.data() + layout.data_offset, sizeof(sizes));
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

} // namespace pcd
} // namespace io
} // namespace l1skeleton
} // namespace pcl
