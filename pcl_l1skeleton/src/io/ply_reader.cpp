/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/io/ply_reader.h>
#include <pcl_l1skeleton/io/text_utils.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
namespace
{
bool
plyTypeFromName(std::string_view name, PlyType& type)
{
  struct Entry
  {
    const char* name;
    PlyType type;
  };
  static const Entry entries[] = {
      {"char", PlyType::Int8},      {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},    {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16},  {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},    {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32},  {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const Entry& entry : entries) {
    if (name == entry.name) {
      type = entry.type;
      return true;
    }
  }
  return false;
}

bool
isIntegerType(PlyType type)
{
  return type != PlyType::Float32 && type != PlyType::Float64;
}

/** Decode one binary scalar. The bytes are assembled explicitly in the file's byte order,
 *  so the code is independent of the host's endianness. */
double
decodeBinary(const unsigned char* bytes, PlyType type, bool big_endian)
{
  const std::size_t size = plyTypeSize(type);
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const std::size_t shift = 8 * (big_endian ? size - 1 - i : i);
    bits |= static_cast<std::uint64_t>(bytes[i]) << shift;
  }
  switch (type) {
  case PlyType::Int8:
    return static_cast<std::int8_t>(static_cast<std::uint8_t>(bits));
  case PlyType::UInt8:
    return static_cast<std::uint8_t>(bits);
  case PlyType::Int16:
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(bits));
  case PlyType::UInt16:
    return static_cast<std::uint16_t>(bits);
  case PlyType::Int32:
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(bits));
  case PlyType::UInt32:
    return static_cast<std::uint32_t>(bits);
  case PlyType::Float32: {
    const std::uint32_t word = static_cast<std::uint32_t>(bits);
    float value;
    std::memcpy(&value, &word, sizeof(value));
    return value;
  }
  case PlyType::Float64: {
    double value;
    std::memcpy(&value, &bits, sizeof(value));
    return value;
  }
  }
  return 0.0;
}

/** Whitespace-separated tokens of an ascii data section. Line structure is not needed:
 *  the header fixes how many tokens every row has. */
class AsciiTokens
{
public:
  AsciiTokens(std::string_view bytes, std::size_t pos) : bytes_(bytes), pos_(pos) {}

  bool
  next(std::string_view& token)
  {
    while (pos_ < bytes_.size() && isBlank(bytes_[pos_]))
      ++pos_;
    if (pos_ >= bytes_.size())
      return false;
    const std::size_t begin = pos_;
    while (pos_ < bytes_.size() && !isBlank(bytes_[pos_]))
      ++pos_;
    token = bytes_.substr(begin, pos_ - begin);
    return true;
  }

  std::size_t
  remaining() const
  {
    return bytes_.size() - pos_;
  }

private:
  static bool
  isBlank(char c)
  {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }

  std::string_view bytes_;
  std::size_t pos_;
};

/** Where the values of one element go: per property, the output column or -1. */
struct ElementPlan
{
  PlyTable* table = nullptr;
  std::vector<int> column_of_property;
};

bool
planElement(const PlyElement& element,
            const std::vector<PlyRequest>& requests,
            std::vector<PlyTable>& tables,
            ElementPlan& plan,
            std::string& error)
{
  plan.table = nullptr;
  plan.column_of_property.assign(element.properties.size(), -1);
  for (std::size_t r = 0; r < requests.size(); ++r) {
    if (requests[r].element != element.name)
      continue;
    PlyTable& table = tables[r];
    table.found = true;
    table.rows = static_cast<std::size_t>(element.count);
    for (std::size_t k = 0; k < requests[r].properties.size(); ++k) {
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        if (element.properties[p].name != requests[r].properties[k])
          continue;
        if (element.properties[p].is_list) {
          error = "property '" + element.properties[p].name + "' of element '" +
                  element.name + "' is a list, a scalar was expected";
          return false;
        }
        table.has_property[k] = true;
        plan.column_of_property[p] = static_cast<int>(k);
      }
    }
    // Element names are unique (checked by the header parser): one table per element.
    plan.table = &table;
    return true;
  }
  return true;
}

std::string
rowContext(const PlyElement& element, std::uint64_t row)
{
  return "element '" + element.name + "' row " + std::to_string(row) + " of " +
         std::to_string(element.count);
}

bool
readBinaryElement(std::string_view bytes,
                  std::size_t& pos,
                  const PlyElement& element,
                  bool big_endian,
                  const ElementPlan& plan,
                  std::string& error)
{
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t min_row_size = 0;
  bool has_list = false;
  for (const PlyProperty& property : element.properties) {
    min_row_size += plyTypeSize(property.is_list ? property.count_type : property.type);
    has_list = has_list || property.is_list;
  }
  if (min_row_size == 0)
    return true; // no property: the rows hold no byte
  const std::size_t remaining = bytes.size() - pos;
  if (element.count > remaining / min_row_size) {
    error = "truncated data: element '" + element.name + "' declares " +
            std::to_string(element.count) + " rows of at least " +
            std::to_string(min_row_size) + " bytes but only " + std::to_string(remaining) +
            " bytes are left";
    return false;
  }
  const bool wanted = plan.table != nullptr && !plan.table->columns.empty();
  if (!has_list && !wanted) {
    pos += static_cast<std::size_t>(element.count) * min_row_size;
    return true;
  }
  if (plan.table != nullptr) {
    for (std::size_t k = 0; k < plan.table->columns.size(); ++k) {
      if (plan.table->has_property[k])
        plan.table->columns[k].reserve(static_cast<std::size_t>(element.count));
    }
  }
  for (std::uint64_t row = 0; row < element.count; ++row) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (property.is_list) {
        const std::size_t count_size = plyTypeSize(property.count_type);
        if (bytes.size() - pos < count_size) {
          error = "truncated data in " + rowContext(element, row);
          return false;
        }
        const double count = decodeBinary(data + pos, property.count_type, big_endian);
        pos += count_size;
        if (count < 0.0) {
          error = "negative list length in property '" + property.name + "' of " +
                  rowContext(element, row);
          return false;
        }
        const std::size_t item_size = plyTypeSize(property.type);
        // count <= 2^32 - 1, so the product cannot overflow 64 bits.
        const std::uint64_t list_bytes = static_cast<std::uint64_t>(count) * item_size;
        if (list_bytes > bytes.size() - pos) {
          error = "truncated data in list '" + property.name + "' of " +
                  rowContext(element, row);
          return false;
        }
        pos += static_cast<std::size_t>(list_bytes);
        continue;
      }
      const std::size_t size = plyTypeSize(property.type);
      if (bytes.size() - pos < size) {
        error = "truncated data in " + rowContext(element, row);
        return false;
      }
      const int column = plan.column_of_property[p];
      if (column >= 0)
        plan.table->columns[static_cast<std::size_t>(column)].push_back(
            decodeBinary(data + pos, property.type, big_endian));
      pos += size;
    }
  }
  return true;
}

bool
readAsciiElement(AsciiTokens& tokens,
                 const PlyElement& element,
                 const ElementPlan& plan,
                 std::string& error)
{
  if (element.properties.empty())
    return true;
  // Every row holds at least one token per property, each followed by a blank but the
  // last one of the file: this bounds the rows by the bytes left before reserving.
  const std::uint64_t min_row_bytes = 2 * element.properties.size();
  if (element.count > (tokens.remaining() + 1) / min_row_bytes) {
    error = "truncated data: element '" + element.name + "' declares " +
            std::to_string(element.count) + " rows but only " +
            std::to_string(tokens.remaining()) + " bytes are left";
    return false;
  }
  if (plan.table != nullptr) {
    for (std::size_t k = 0; k < plan.table->columns.size(); ++k) {
      if (plan.table->has_property[k])
        plan.table->columns[k].reserve(static_cast<std::size_t>(element.count));
    }
  }
  std::string_view token;
  for (std::uint64_t row = 0; row < element.count; ++row) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (!tokens.next(token)) {
        error = "truncated data: the file ends in " + rowContext(element, row);
        return false;
      }
      if (property.is_list) {
        double count = 0.0;
        if (!parseDouble(token, count) || !(count >= 0.0) || count != std::floor(count) ||
            count > static_cast<double>(std::numeric_limits<std::uint32_t>::max())) {
          error = "bad list length '" + excerpt(token) + "' in property '" + property.name +
                  "' of " + rowContext(element, row);
          return false;
        }
        for (std::uint64_t i = 0; i < static_cast<std::uint64_t>(count); ++i) {
          if (!tokens.next(token)) {
            error = "truncated data: the file ends in list '" + property.name + "' of " +
                    rowContext(element, row);
            return false;
          }
        }
        continue;
      }
      const int column = plan.column_of_property[p];
      if (column < 0)
        continue;
      double value = 0.0;
      if (!parseDouble(token, value)) {
        error = "'" + excerpt(token) + "' is not a number, in property '" + property.name +
                "' of " + rowContext(element, row);
        return false;
      }
      plan.table->columns[static_cast<std::size_t>(column)].push_back(value);
    }
  }
  return true;
}

} // namespace

std::size_t
plyTypeSize(PlyType type)
{
  switch (type) {
  case PlyType::Int8:
  case PlyType::UInt8:
    return 1;
  case PlyType::Int16:
  case PlyType::UInt16:
    return 2;
  case PlyType::Int32:
  case PlyType::UInt32:
  case PlyType::Float32:
    return 4;
  case PlyType::Float64:
    return 8;
  }
  return 0;
}

bool
parsePlyHeader(std::string_view bytes, PlyHeader& header, std::string& error)
{
  header = PlyHeader();
  if (bytes.substr(0, 4) != "ply\n" && bytes.substr(0, 5) != "ply\r\n") {
    error = "not a PLY file: it does not start with a 'ply' line";
    return false;
  }
  bool has_format = false;
  std::size_t pos = 0;
  for (std::size_t line_number = 1;; ++line_number) {
    const std::size_t newline = bytes.find('\n', pos);
    if (newline == std::string_view::npos) {
      error = "malformed PLY header: no 'end_header' line";
      return false;
    }
    const std::string_view line = bytes.substr(pos, newline - pos);
    const std::vector<std::string_view> words = splitWords(line);
    pos = newline + 1;
    const std::string where = "PLY header line " + std::to_string(line_number) + ": ";
    if (line_number == 1 || words.empty())
      continue; // the magic line, or a blank line
    const std::string_view keyword = words.front();
    if (keyword == "comment" || keyword == "obj_info")
      continue;
    if (keyword == "format") {
      if (has_format || words.size() != 3) {
        error = where + (has_format ? "second 'format' line" : "expected 'format <type> 1.0'");
        return false;
      }
      if (words[1] == "ascii")
        header.format = PlyFormat::Ascii;
      else if (words[1] == "binary_little_endian")
        header.format = PlyFormat::BinaryLittleEndian;
      else if (words[1] == "binary_big_endian")
        header.format = PlyFormat::BinaryBigEndian;
      else {
        error = where + "unknown format '" + excerpt(words[1]) + "'";
        return false;
      }
      has_format = true;
    }
    else if (keyword == "element") {
      PlyElement element;
      if (words.size() != 3 || !parseUnsigned(words[2], element.count)) {
        error = where + "expected 'element <name> <count>'";
        return false;
      }
      element.name = std::string(words[1]);
      for (const PlyElement& other : header.elements) {
        if (other.name == element.name) {
          error = where + "element '" + excerpt(element.name) + "' declared twice";
          return false;
        }
      }
      header.elements.push_back(element);
    }
    else if (keyword == "property") {
      if (header.elements.empty()) {
        error = where + "property before any element";
        return false;
      }
      PlyProperty property;
      bool ok = false;
      if (words.size() == 5 && words[1] == "list") {
        property.is_list = true;
        ok = plyTypeFromName(words[2], property.count_type) &&
             plyTypeFromName(words[3], property.type);
        if (ok && !isIntegerType(property.count_type)) {
          error = where + "the length of a list must have an integer type";
          return false;
        }
        property.name = std::string(words[4]);
      }
      else if (words.size() == 3) {
        ok = plyTypeFromName(words[1], property.type);
        property.name = std::string(words[2]);
      }
      if (!ok) {
        error = where + "expected 'property <type> <name>' or 'property list <count type> "
                        "<item type> <name>' with PLY type names, got '" +
                excerpt(line) + "'";
        return false;
      }
      PlyElement& element = header.elements.back();
      for (const PlyProperty& other : element.properties) {
        if (other.name == property.name) {
          error = where + "property '" + excerpt(property.name) + "' declared twice in element '" +
                  excerpt(element.name) + "'";
          return false;
        }
      }
      element.properties.push_back(property);
    }
    else if (keyword == "end_header") {
      if (!has_format) {
        error = where + "'end_header' before any 'format' line";
        return false;
      }
      header.data_offset = pos;
      return true;
    }
    else {
      error = where + "unknown keyword '" + excerpt(keyword) + "'";
      return false;
    }
  }
}

bool
readPly(std::string_view bytes,
        const std::vector<PlyRequest>& requests,
        std::vector<PlyTable>& tables,
        std::string& error)
{
  tables.assign(requests.size(), PlyTable());
  for (std::size_t r = 0; r < requests.size(); ++r) {
    tables[r].has_property.assign(requests[r].properties.size(), false);
    tables[r].columns.resize(requests[r].properties.size());
  }
  PlyHeader header;
  if (!parsePlyHeader(bytes, header, error))
    return false;

  std::size_t pos = header.data_offset;
  AsciiTokens tokens(bytes, pos);
  const bool big_endian = header.format == PlyFormat::BinaryBigEndian;
  for (const PlyElement& element : header.elements) {
    ElementPlan plan;
    if (!planElement(element, requests, tables, plan, error))
      return false;
    const bool ok = header.format == PlyFormat::Ascii
                        ? readAsciiElement(tokens, element, plan, error)
                        : readBinaryElement(bytes, pos, element, big_endian, plan, error);
    if (!ok)
      return false;
  }
  return true;
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
