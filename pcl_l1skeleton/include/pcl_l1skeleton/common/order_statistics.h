/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief The element of rank n/2 of n values: the median for an odd count, the upper of
 *  the two middle values for an even one (a value of the set, which a scale or a threshold
 *  taken from it needs to be); `none` for no values. Linear time (std::nth_element).
 *  The mean of the two middle values is median() (recentering/circle_statistics.h). */
template <typename T>
T
upperMedian(std::vector<T> values, T none = T{})
{
  if (values.empty())
    return none;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

} // namespace l1skeleton
} // namespace pcl
