/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>

#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
/** \brief Write a skeleton graph, the format chosen by the extension:
 *  - .ply: ascii PLY with `element vertex` (float x, y, z, float radius, uchar label,
 *    int branch) and `element edge` (int vertex1, int vertex2), as MeshLab, CloudCompare
 *    and Open3D (read_line_set) read it; label is the SkeletonNodeType value;
 *  - .obj: `v x y z` lines and `l i j` lines (1-based);
 *  - .pcd: the nodes alone (binary PCD of PointXYZ).
 *  Written to a temporary file next to path and renamed over it only when complete.
 * \return true on success; false (with error set) for an unknown extension, a missing
 *  folder, an unwritable path, or a skeleton whose edges reference missing nodes */
bool
writeSkeleton(const std::string& path, const CurveSkeleton& skeleton, std::string& error);

/** \brief Read a skeleton graph written by writeSkeleton as .ply (ascii or binary): nodes,
 *  edges, and radius/label/branch when present (else radius 0, types from degrees,
 *  branch -1). point_to_node is left empty.
 * \return true on success; false (with error set) on a missing or malformed file, or edges
 *  that reference missing nodes */
bool
readSkeletonPLY(const std::string& path, CurveSkeleton& skeleton, std::string& error);

} // namespace io
} // namespace l1skeleton
} // namespace pcl
