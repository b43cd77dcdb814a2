/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Root of a in a union-find forest (parent[r] == r at a root), halving the path on
 *  the way. */
inline int
unionFindRoot(std::vector<int>& parent, int a)
{
  while (parent[static_cast<std::size_t>(a)] != a) {
    int& up = parent[static_cast<std::size_t>(a)];
    up = parent[static_cast<std::size_t>(up)];
    a = up;
  }
  return a;
}

} // namespace l1skeleton
} // namespace pcl
