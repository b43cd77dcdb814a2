/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
/** \brief Encoding of the data section of a PLY file. */
enum class PlyFormat
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

/** \brief Scalar types of PLY properties (both the old "uchar" and the sized "uint8" names
 *  map to the same type). */
enum class PlyType
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

/** \brief Size in bytes of a PLY scalar type in the binary encodings. */
std::size_t
plyTypeSize(PlyType type);

/** \brief One `property` line of a PLY header. */
struct PlyProperty
{
  std::string name;
  PlyType type = PlyType::Float32;       //!< scalar type, or item type of a list
  bool is_list = false;                  //!< `property list <count type> <item type> name`
  PlyType count_type = PlyType::UInt8;   //!< type of the item count of a list
};

/** \brief One `element` of a PLY header with its properties, in file order. */
struct PlyElement
{
  std::string name;
  std::uint64_t count = 0; //!< number of rows declared
  std::vector<PlyProperty> properties;
};

/** \brief A parsed PLY header. */
struct PlyHeader
{
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;  //!< in file order (data sections follow this order)
  std::size_t data_offset = 0;       //!< byte offset of the data, just after `end_header`
};

/** \brief Parse the header of a PLY file held in memory.
 *
 * Accepts `comment` and `obj_info` lines, blank lines, CR-LF line ends, every PLY type
 * name (char/uchar/short/ushort/int/uint/float/double and int8 ... float64) and list
 * properties. Refuses a missing `ply` magic line, a missing or unknown `format`, unknown
 * keywords or types, a list whose count type is not an integer, properties outside an
 * element, duplicate element or property names, and a header without `end_header`.
 * \param[in] bytes the whole file
 * \param[out] header the elements and where their data starts
 * \param[out] error what is wrong (with the header line number) when false is returned
 * \return true when the header is well formed */
bool
parsePlyHeader(std::string_view bytes, PlyHeader& header, std::string& error);

/** \brief Scalar properties to read from one element. */
struct PlyRequest
{
  std::string element;                 //!< element name, e.g. "vertex"
  std::vector<std::string> properties; //!< property names, e.g. {"x", "y", "z"}
};

/** \brief The values read for one PlyRequest. */
struct PlyTable
{
  bool found = false;    //!< the element exists in the file
  std::size_t rows = 0;  //!< its number of rows
  /** \brief Per requested property: whether the element has it. */
  std::vector<bool> has_property;
  /** \brief Per requested property: its rows values (empty when absent), converted
   *  exactly to double (every PLY scalar type fits). */
  std::vector<std::vector<double>> columns;
};

/** \brief Read named scalar properties of named elements from a PLY file held in memory.
 *
 * Every element is walked in file order, so elements and properties that are not asked
 * for (faces, lists, a camera element, colours...) are skipped correctly wherever they
 * are. Every count is checked against the bytes left before anything is allocated, so a
 * truncated or hostile file gives false, never a crash or a huge allocation. Bytes after
 * the last element are ignored.
 * \param[in] bytes the whole file
 * \param[in] requests what to read
 * \param[out] tables one table per request, in the same order
 * \param[out] error what is wrong when false is returned
 * \return true on success; false on a malformed header, truncated data, a value that is
 *  not a number (ascii), a negative or non-integral list count, or a requested property
 *  that is a list */
bool
readPly(std::string_view bytes,
        const std::vector<PlyRequest>& requests,
        std::vector<PlyTable>& tables,
        std::string& error);

} // namespace io
} // namespace l1skeleton
} // namespace pcl
