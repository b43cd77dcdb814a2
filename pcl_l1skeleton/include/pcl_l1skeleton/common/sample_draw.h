/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Indices of m distinct points out of n, drawn with the given seed, sorted. The
 *  draw uses the raw output of std::mt19937_64 (whose sequence the C++ standard fixes), so
 *  it is the same with every compiler and standard library. */
std::vector<int>
drawSamples(std::size_t n, std::size_t m, std::uint64_t seed);

} // namespace l1skeleton
} // namespace pcl
