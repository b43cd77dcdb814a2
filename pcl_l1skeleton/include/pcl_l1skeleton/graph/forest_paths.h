/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Lengths of the paths of a forest (edge length: the distance between its nodes),
 *  each in O(log n) after an O(n log n) set-up: every tree is rooted at its lowest node,
 *  the path between two nodes runs through their lowest common ancestor, found by binary
 *  lifting, and its length is the difference of the distances from the root.
 *
 *  spanningSkeleton asks for each left-out candidate whether the graph has a path between
 *  its ends shorter than a bound. In a forest every path is unique, and closing holes only
 *  adds ways round, so a short forest path answers "no hole" without a search; where nodes
 *  stand much closer together than the contact distance (a thin wire), that is nearly every
 *  one of hundreds of thousands of candidates. */
class ForestPaths
{
public:
  /** \param[in] nodes node positions
   *  \param[in] forest_adjacency adjacency lists of a forest (no cycle) over the nodes */
  ForestPaths(const Points& nodes, const std::vector<std::vector<int>>& forest_adjacency);

  /** \brief Length of the forest's path between a and b (0 when a == b), or infinity when
   *  they are in different trees. It is the difference of two sums from the root, so it
   *  may be off by the rounding of those sums: errorBound(a, b). */
  double
  length(int a, int b) const;

  /** \brief An upper bound on the rounding in length(a, b), and in any other sum of the
   *  path's edge lengths (a shortest-path search's): a sum of k lengths is off by at most
   *  k units of rounding of its magnitude, and the path has no more edges than the two
   *  depths together, nor more length than the two distances from the root; twice that. */
  double
  errorBound(int a, int b) const;

private:
  int
  commonAncestor(int a, int b) const;

  std::vector<int> tree_;          // tree id of every node
  std::vector<int> depth_;         // edges from the root
  std::vector<double> from_root_;  // path length from the root
  std::vector<std::vector<int>> up_; // up_[k][v]: the 2^k-th ancestor of v (the root's is itself)
};

} // namespace l1skeleton
} // namespace pcl
