/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <ostream>
#include <string>
#include <string_view>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
/** \name Readers and writers of the point cloud formats, one per format.
 *  readPointCloud and writePointCloud choose among them by extension and add the file
 *  name to the messages; these functions' messages describe the problem only. Readers
 *  leave cloud unorganized (height 1) with is_dense telling whether every point is
 *  finite, and do not refuse an empty result (the caller decides). */
///@{

/** \brief Read the x, y, z properties of the `vertex` element of a PLY file in memory
 *  (any encoding, any scalar type; see readPly).
 * \param[in] bytes the whole file
 * \param[out] cloud the points
 * \param[out] error what is wrong when false is returned
 * \return false on a malformed or truncated file, a missing vertex element or x/y/z
 *  property, or a coordinate outside the float range */
bool
readPlyCloud(std::string_view bytes, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error);

/** \brief Write a binary little endian PLY with one vertex element (float x, y, z).
 * \param[in] out a binary stream
 * \param[in] cloud the points (organization is not kept)
 * \param[out] error set when false is returned
 * \return false when the stream fails */
bool
writePlyCloud(std::ostream& out, const pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error);

/** \brief Read a text cloud in memory (.xyz, .txt, .csv): one point per line, x y z as the
 *  first three columns separated by spaces, tabs or commas (mixed allowed; one comma
 *  between two columns at most, blanks around it allowed); further columns are ignored.
 *  Blank lines, '#' comments (whole lines or line ends), a UTF-8 byte order mark and a
 *  first non-numeric line (a header such as "x,y,z") are skipped.
 * \param[in] bytes the whole file
 * \param[out] cloud the points
 * \param[out] error "line N: ..." when false is returned
 * \return false on any other line that does not start with three numbers */
bool
readTextCloud(std::string_view bytes, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error);

/** \brief Write one "x<sep>y<sep>z" line per point with the shortest text that reads back
 *  as the same float.
 * \param[in] out the stream
 * \param[in] cloud the points (organization is not kept; NaN written as "nan")
 * \param[in] separator ' ' for .xyz/.txt, ',' for .csv
 * \param[in] header_line write an "x<sep>y<sep>z" first line (for spreadsheets)
 * \param[out] error set when false is returned
 * \return false when the stream fails */
bool
writeTextCloud(std::ostream& out,
               const pcl::PointCloud<pcl::PointXYZ>& cloud,
               char separator,
               bool header_line,
               std::string& error);

/** \brief Read a PCD file in memory: DATA ascii, binary or binary_compressed (LZF), with
 *  the library's own decoder rather than PCL io's (whose VTK and driver libraries cost
 *  every program that loads them 15 to 60 ms of start-up). The header is checked against the
 *  size of the data before anything is decoded, and whatever PCL would read in another way
 *  than this reader is refused (keywords after DATA, repeated keywords, a line of blanks in
 *  the header, padding fields "_" in binary_compressed data), so that both read the same
 *  points from any file this one accepts. Organized clouds keep width, height and NaN
 *  points. x, y, z fields of any numeric type are accepted (converted to float, refused
 *  beyond the float range), the first field of each name being taken, and the first element
 *  of a field of several elements; other fields are skipped. In ascii data, empty lines and
 *  lines of blanks are skipped and lines after the last point ignored; a line with another
 *  number of values than the fields have, or a coordinate that is not a number of its
 *  field's TYPE and SIZE ("nan" and "inf" in any case are numbers for the float types), is
 *  refused with its line number (PCL would read 0 there).
 * \param[in] bytes the whole file
 * \param[out] cloud the points
 * \param[out] error what is wrong when false is returned
 * \return false on an inconsistent header, missing x/y/z fields, truncated or corrupt data */
bool
readPcdBuffer(std::string_view bytes, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error);

/** \brief Write a binary PCD of float x, y, z, byte for byte what
 *  pcl::io::savePCDFileBinary writes for the cloud: its width, height and viewpoint in the
 *  header, then 12 bytes per point.
 * \param[in] out a binary stream
 * \param[in] cloud the points (an empty cloud gives a header with POINTS 0, as in PCL)
 * \param[out] error set when false is returned
 * \return false when the stream fails */
bool
writePcdCloud(std::ostream& out, const pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error);

///@}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
