/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/graph/inside_test.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief What the data far from the skeleton look like: one cluster of them, with
 *  lambda_1 >= lambda_2 >= lambda_3 the eigenvalues of its points' covariance. */
struct UncoveredCluster
{
  std::vector<int> points;                             //!< indices into the input points
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  //!< mean of the points
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();     //!< principal axis (unit)
  double t_min = 0.0, t_max = 0.0; //!< extent of the points along the axis, from the centroid
  double elongation = 1.0;         //!< sqrt(lambda_2 / lambda_1): 0 for a segment
  double roundness = 0.0;          //!< sqrt(lambda_3 / lambda_2): 1 for a round cross-section
  double tube_radius = 0.0;        //!< median distance of the points from the axis
  double radial_spread = 1.0;      //!< median |distance - tube_radius| / tube_radius
};

/** \brief Centroid, principal axis, extent along it and the shape measures of the given
 *  input points (at least one).
 * \param[in] members indices into points
 * \param[in] points the input points Q */
UncoveredCluster
describeCluster(std::vector<int> members, const Points& points);

/** \brief The input points that no skeleton node accounts for, in clusters.
 *
 * The uncovered points are those that assignPointsToNodes leaves without a node (farther
 * from their nearest node than its limit). Uncovered points closer than link to one another
 * form one cluster; clusters of fewer than 30 points (outliers) are dropped.
 * \param[in] node_of_point per input point its node or -1 (assignPointsToNodes)
 * \param[in] points the input points Q
 * \param[in] link the largest distance between neighbours of one cluster
 * \return the clusters, largest first (equal sizes in the order of their first point) */
std::vector<UncoveredCluster>
uncoveredClusters(const std::vector<int>& node_of_point, const Points& points, double link);

/** \brief Whether a cluster is the surface of a straight tube: longer than 2 h0 along its
 *  axis, elongated (sqrt(lambda_2 / lambda_1) at most 0.3), round across (sqrt(lambda_3 /
 *  lambda_2) at least 0.6) and at a nearly constant distance from its axis (median
 *  deviation at most 0.15 of it), which a chain of outliers or a one-sided strip is not. */
bool
isStraightTube(const UncoveredCluster& cluster, double h0);

/** \brief Give a skeleton to the straight tubes of the data that it left without one.
 *
 * The contraction may leave a whole tube without samples where the scan is sparse (a
 * cube edge in the thin part of a non-uniform scan): its points are then assigned to no
 * node. The uncovered points are clustered (uncoveredClusters, linked within h0 / 2); for
 * every cluster that isStraightTube accepts, a chain is laid along its axis between the
 * extremes of its points, with nodes node_spacing apart, each with the cluster's measured
 * radius, and each of its two ends is joined to the nearest node of the skeleton when that
 * node is within 2 h0 plus 3 of its local radii and the segment between them stays in the
 * data (InsideTest). A chain that joins nothing is dropped: the skeleton gains no component
 * (two objects apart, or a ghost of the scan, stay apart).
 * \param[in,out] graph the skeleton
 * \param[in,out] radius per node its radius; the new nodes' are appended
 * \param[in] node_of_point per input point its node or -1 (assignPointsToNodes on graph)
 * \param[in] points the input points Q
 * \param[in] inside inside test over the input points
 * \param[in] h0 the initial neighbourhood radius
 * \param[in] node_spacing spacing of the new chains' nodes
 * \return the number of chains added */
int
recoverUncoveredTubes(Graph& graph,
                      std::vector<double>& radius,
                      const std::vector<int>& node_of_point,
                      const Points& points,
                      const InsideTest& inside,
                      double h0,
                      double node_spacing);

} // namespace l1skeleton
} // namespace pcl
