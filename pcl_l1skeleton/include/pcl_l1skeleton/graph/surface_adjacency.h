/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>

#include <limits>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief The nearest node of a point and its squared distance. */
struct NearestNode
{
  int node = -1; //!< -1 when there is no node
  double sqr_distance = std::numeric_limits<double>::infinity();
};

/** \brief The nearest node of every input point (ties to the lower index), whatever its
 *  distance: what assignPointsToNodes limits, kept for the passes after it that need the
 *  same search (recoverResidualBranches).
 * \param[in] points input points
 * \param[in] nodes skeleton nodes
 * \param[in] cell grid cell size for the node search (any positive size gives the same
 *  answer, not at the same cost)
 * \param[in] threads number of threads (0: all); the result does not depend on it */
std::vector<NearestNode>
nearestNodes(const Points& points, const Points& nodes, double cell, int threads);

/** \brief The nearest node of each listed input point, in the order of the list: the same
 *  search as the overload over every point (whose result, restricted to the list, it is).
 * \param[in] which indices into points */
std::vector<NearestNode>
nearestNodes(const Points& points,
             const std::vector<int>& which,
             const Points& nodes,
             double cell,
             int threads);

/** \brief Per point its nearest node when within that node's limit, else -1. */
std::vector<int>
nodesWithinLimits(const std::vector<NearestNode>& nearest, const std::vector<double>& limit);

/** \brief Nearest node of every input point, or -1 when it is farther than the node's
 *  limit (an outlier, or a part of the cloud the skeleton does not reach).
 * \param[in] points input points
 * \param[in] nodes skeleton nodes
 * \param[in] limit per node the largest distance of a point it takes
 * \param[in] cell grid cell size for the node search (about the node spacing)
 * \param[in] threads number of threads (0: all); the result does not depend on it */
std::vector<int>
assignPointsToNodes(const Points& points,
                    const Points& nodes,
                    const std::vector<double>& limit,
                    double cell,
                    int threads);

/** \brief A pair of nodes whose input points touch, and how many point pairs touch. */
struct NodeContact
{
  Edge nodes; //!< (a, b), a < b
  int count;  //!< number of touching point pairs
};

/** \brief Node pairs whose input points are neighbours on the scanned surface: for every
 *  pair of input points closer than eps assigned to different nodes, the pair of nodes is
 *  counted. Two skeleton nodes are connected in the shape exactly when the surface parts
 *  they stand for touch, so these contacts give the skeleton's connectivity from the data
 *  itself, even where tracing and bridges left gaps.
 * The scan uses a grid of its own over the points (not an injected search): it is one
 * fixed-radius query per input point, the largest such pass after the density weights.
 * \param[in] points input points
 * \param[in] node_of_point per input point its node or -1 (assignPointsToNodes)
 * \param[in] eps contact distance between input points
 * \param[in] threads number of threads (0: all); the result does not depend on it
 * \return the contacts, sorted by node pair */
std::vector<NodeContact>
surfaceContacts(const Points& points,
                const std::vector<int>& node_of_point,
                double eps,
                int threads);

} // namespace l1skeleton
} // namespace pcl
