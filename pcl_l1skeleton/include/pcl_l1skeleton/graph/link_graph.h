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
/** \brief The connections between samples made during contraction: consecutive samples of a
 *  traced branch, a branch end and its bridge point, and joints (Section 4.2).
 *
 * Adjacency sets kept sorted, so that every traversal is deterministic. When a sample is
 * absorbed into another (bridges collapsing into a joint, a redundant sample next to a
 * branch), its links move to the sample that replaces it, so connectivity is never lost.
 */
class LinkGraph
{
public:
  explicit LinkGraph(std::size_t size = 0) : adjacency_(size) {}

  std::size_t
  size() const
  {
    return adjacency_.size();
  }

  /** \brief Link a and b (no-op for a == b or an existing link). */
  void
  link(int a, int b);

  /** \brief Remove the link between a and b if present. */
  void
  unlink(int a, int b);

  bool
  linked(int a, int b) const;

  /** \brief Move every link of from to into (dropping the link between them), so that
   *  from ends with no link. */
  void
  absorb(int from, int into);

  const std::vector<int>&
  neighbors(int a) const
  {
    return adjacency_[static_cast<std::size_t>(a)];
  }

  int
  degree(int a) const
  {
    return static_cast<int>(adjacency_[static_cast<std::size_t>(a)].size());
  }

  /** \brief Every link once, as (a, b) with a < b, sorted. */
  std::vector<Edge>
  edges() const;

private:
  std::vector<std::vector<int>> adjacency_;
};

} // namespace l1skeleton
} // namespace pcl
