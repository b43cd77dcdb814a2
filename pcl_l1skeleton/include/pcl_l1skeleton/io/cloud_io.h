/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
/** \brief Read a point cloud, the format chosen by the file extension (case-insensitive):
 *  - .pcd: any PCD (ascii, binary, binary_compressed) with x, y, z fields;
 *  - .ply: ascii, binary_little_endian or binary_big_endian; the x, y, z properties of the
 *    vertex element, of any scalar type; other properties and elements are ignored;
 *  - .xyz, .txt, .csv: one point per line, x y z as the first three columns, separated by
 *    spaces, tabs or commas; blank lines, '#' comments and a non-numeric header line skipped.
 * Organized PCD clouds keep their width and height (NaN points are kept as they are).
 * \param[in] path the file to read
 * \param[out] cloud the points (cleared first)
 * \param[out] error a message naming the file and the problem, when false is returned
 * \return true on success; false on a missing, unreadable, truncated or malformed file, an
 *  unknown extension, or a file with no point */
bool
readPointCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error);

/** \brief Read a point cloud from the bytes of a file held in memory, with the same
 *  formats and checks as readPointCloud (for data that does not come from a file, and for
 *  fuzzing). A .pcd buffer goes through a temporary file in the system's temporary folder,
 *  because PCL reads PCD from files only.
 * \param[in] bytes the content of the file
 * \param[in] extension the format, as an extension with or without its dot, any case
 *  (".ply", "xyz", "CSV")
 * \param[out] cloud the points (cleared first)
 * \param[out] error a message when false is returned
 * \return true on success; false on a truncated or malformed buffer, an unknown extension,
 *  or no point */
bool
readPointCloudFromBuffer(const std::string& bytes,
                         const std::string& extension,
                         pcl::PointCloud<pcl::PointXYZ>& cloud,
                         std::string& error);

/** \brief Write a point cloud, the format chosen by the extension: .pcd (binary), .ply
 *  (binary little endian), .xyz/.txt (ascii, space separated), .csv (comma separated).
 *  Written to a temporary file in the same folder and renamed, so an interrupted run never
 *  leaves a half-written file.
 *  Organized clouds keep width and height in .pcd only; NaN points are written as they are.
 * \return true on success; false (with error set) when the folder is missing, the file
 *  cannot be written, the extension is unknown, or the cloud is empty (readPointCloud
 *  would refuse the file) */
bool
writePointCloud(const std::string& path,
                const pcl::PointCloud<pcl::PointXYZ>& cloud,
                std::string& error);

/** \brief Lower-case extension of path with its dot (".ply"), or "" when there is none. */
std::string
extensionOf(const std::string& path);

} // namespace io
} // namespace l1skeleton
} // namespace pcl
