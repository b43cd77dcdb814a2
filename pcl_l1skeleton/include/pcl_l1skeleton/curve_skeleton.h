/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl/Vertices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <vector>

namespace pcl
{
/** \brief Role of a node in a curve skeleton graph, from its degree. */
enum class SkeletonNodeType : std::uint8_t
{
  Isolated = 0, //!< degree 0: a skeleton made of a single node
  End = 1,      //!< degree 1: a free end of a branch
  Interior = 2, //!< degree 2: inside a branch
  Junction = 3  //!< degree 3 or more: where branches meet
};

/** \brief An explicit curve skeleton graph: nodes, undirected edges and per-node attributes.
 *
 * Invariants (checked by the tests): every edge holds two distinct valid node indices, no
 * edge appears twice, and every per-node vector has nodes.size() entries. A junction node is
 * a single node shared by all the branches that meet there.
 */
struct CurveSkeleton
{
  /** \brief Node positions, in the frame of the input cloud. */
  pcl::PointCloud<pcl::PointXYZ> nodes;
  /** \brief #E edges, each a pcl::Vertices holding two node indices. */
  std::vector<pcl::Vertices> edges;
  /** \brief Per node: the branch it lies on, -1 for junctions (which belong to several). */
  std::vector<int> node_branch;
  /** \brief Per node: end, interior or junction (from its degree). */
  std::vector<SkeletonNodeType> node_type;
  /** \brief Per node: the local thickness (radius of the shape around the node), in input units. */
  std::vector<float> node_radius;
  /** \brief Per point of the input cloud (same size as the input cloud): the node that the
   *  point belongs to, or -1 for points that were not used (outside the indices, not finite)
   *  or that were judged outliers. */
  std::vector<int> point_to_node;
  /** \brief Number of branches: maximal chains between junctions and ends (a closed loop
   *  without junction is one branch). Branch ids run from 0 to num_branches - 1. */
  int num_branches = 0;

  /** \brief Remove everything. */
  void
  clear()
  {
    nodes.clear();
    edges.clear();
    node_branch.clear();
    node_type.clear();
    node_radius.clear();
    point_to_node.clear();
    num_branches = 0;
  }

  /** \brief True when the skeleton has no node. */
  bool
  empty() const
  {
    return nodes.empty();
  }
};

/** \brief Label of a sample during contraction, as the paper's figures colour them. */
enum class SampleLabel : std::uint8_t
{
  NonBranch = 0, //!< still contracting (red in the paper)
  Branch = 1,    //!< frozen on a detected branch (green)
  Bridge = 2,    //!< non-branch sample linked to a branch end (blue)
  Removed = 3    //!< dropped: an outlier or a redundant sample
};

/** \brief What the observer hook of L1MedialSkeleton receives after each contraction
 *  iteration and after each stage (neighbourhood size). Positions are in the input frame. */
struct ContractionState
{
  const pcl::PointCloud<pcl::PointXYZ>* samples = nullptr; //!< current sample positions
  const std::vector<SampleLabel>* labels = nullptr;         //!< one label per sample
  double h = 0.0;            //!< current neighbourhood radius (input units)
  int stage = 0;             //!< index of the neighbourhood size h_k
  int iteration = 0;         //!< iteration inside the stage (after the last one at stage end)
  bool end_of_stage = false; //!< true for the call made after branch detection of a stage
};

} // namespace pcl
