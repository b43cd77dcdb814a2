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
 *  Per-node vectors may be empty: radius 0, label from the node degree, branch -1.
 * \return true on success; false (with error set, nothing written) for an unknown
 *  extension, a missing folder, an unwritable path, or a skeleton that is empty, has an
 *  edge that does not join two distinct existing nodes, or a per-node vector whose size is
 *  neither 0 nor nodes.size() */
bool
writeSkeleton(const std::string& path, const CurveSkeleton& skeleton, std::string& error);

/** \brief Read a skeleton graph written by writeSkeleton as .ply (ascii or binary): nodes,
 *  edges, and radius/label/branch when present (else radius 0, types from degrees,
 *  branch -1). point_to_node is left empty.
 * \return true on success; false (with error set) on a missing or malformed file, no
 *  node, edges that reference missing nodes (or join a node to itself), a label that is
 *  not a SkeletonNodeType, or a branch below -1 */
bool
readSkeletonPLY(const std::string& path, CurveSkeleton& skeleton, std::string& error);

} // namespace io
} // namespace l1skeleton
} // namespace pcl
