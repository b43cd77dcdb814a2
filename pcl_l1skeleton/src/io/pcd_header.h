/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * The PCD header: parsed and checked against the size of the data before any byte of the
 * data is decoded (private to the I/O library).
 */
#pragma once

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
namespace pcd
{
/** One entry of the FIELDS line with its SIZE, TYPE and COUNT. */
struct Field
{
  std::string name;
  std::uint64_t size = 4;   //!< bytes of one element: 1, 2, 4 or 8
  char type = 'F';          //!< 'F' (float), 'I' (signed) or 'U' (unsigned integer)
  std::uint64_t count = 1;  //!< elements per point
  std::uint64_t offset = 0; //!< first byte within a point of the binary encoding
  std::uint64_t token = 0;  //!< first word of the field on a line of the ascii encoding
};

/** What a PCD header promises about the data that follows it. */
struct Layout
{
  std::vector<Field> fields;
  std::uint64_t point_step = 0;   //!< bytes per point in the binary encodings
  std::uint64_t values = 0;       //!< numbers per point (sum of the COUNTs)
  std::uint64_t width = 0;        //!< WIDTH (POINTS when absent)
  std::uint64_t height = 1;       //!< HEIGHT
  std::uint64_t points = 0;       //!< WIDTH x HEIGHT
  std::string data;               //!< ascii, binary or binary_compressed
  std::uint64_t data_offset = 0;  //!< first byte after the DATA line
  std::uint64_t data_line = 0;    //!< number of the DATA line (the first line is 1)
};

/** \brief Parse the header that starts bytes and check every count in it.
 * \param[in] bytes the file, or at least its header
 * \param[out] layout the fields and the data's encoding and size
 * \param[out] error what is wrong when false is returned
 * \return false on a malformed header or one that PCL would read differently */
bool
parseHeader(std::string_view bytes, Layout& layout, std::string& error);

/** \brief Check that the data after the header can hold what the header promises, so that
 *  nothing is allocated from the header's counts alone.
 * \param[in] bytes the whole file
 * \param[in] layout from parseHeader
 * \param[out] error what is wrong when false is returned
 * \return false when the data is too short (or the compressed sizes are inconsistent) */
bool
checkDataSize(std::string_view bytes, const Layout& layout, std::string& error);

} // namespace pcd
} // namespace io
} // namespace l1skeleton
} // namespace pcl
