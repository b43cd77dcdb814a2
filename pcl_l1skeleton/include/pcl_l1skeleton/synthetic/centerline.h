/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
/** \brief The ground truth of a synthetic shape: a graph of polyline vertices with a tube
 *  radius per vertex.
 *
 * The solid of an edge (a, b) is the set of points whose distance to the segment [a, b] is
 * at most the radius at their closest point of the segment, the radius varying linearly from
 * radius[a] to radius[b]: a truncated cone between the planes through a and b, closed by a
 * half ball at each end. The shape is the union of the solids of all edges.
 */
struct Centerline
{
  Points nodes;               //!< #V polyline vertices
  std::vector<double> radius; //!< #V tube radius at each vertex (> 0)
  std::vector<Edge> edges;    //!< #E segments (i, j), i != j
};

/** \brief Check that a centerline describes a valid union of tubes: at least one edge;
 *  finite nodes; one finite positive radius per node; edges between distinct existing nodes,
 *  none twice; no zero-length edge; the radius changing along each edge by less than its
 *  length (so the cone is not steeper than 45 degrees); no node without an edge.
 * \param[in] centerline the centerline to check
 * \param[out] error what is wrong (naming the node or edge), when false is returned
 * \return true when valid */
bool
checkCenterline(const Centerline& centerline, std::string& error);

/** \brief #V number of edges at each node. Edges with invalid indices are skipped. */
std::vector<int>
nodeDegrees(const Centerline& centerline);

/** \brief Sum of the edge lengths. */
double
totalLength(const Centerline& centerline);

/** \brief Number of connected components (an isolated node is a component). */
int
numComponents(const Centerline& centerline);

/** \brief Number of independent loops (first Betti number): E - V + C. */
int
numLoops(const Centerline& centerline);

/** \brief Number of junctions: nodes of degree 3 or more. */
int
numJunctions(const Centerline& centerline);

/** \brief Number of free ends: nodes of degree 1. */
int
numEnds(const Centerline& centerline);

/** \brief Axis-aligned bounding box of the union of tubes (the nodes grown by their
 *  radius, which bounds the cones as well). Empty for a centerline without nodes. */
Eigen::AlignedBox3d
tubeBoundingBox(const Centerline& centerline);

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
