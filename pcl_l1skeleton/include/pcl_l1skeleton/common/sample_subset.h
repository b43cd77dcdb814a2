/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace pcl
{
namespace l1skeleton
{
/** \brief Samples a weighted mean over the samples within h needs. The repulsion of
 *  Eq. (4) and the PCA of Eq. (2) are such means, and contracted samples crowd onto the
 *  skeleton: with 5% of a large cloud a neighbourhood holds thousands of them. Where they
 *  hold on average at least twice this many, only every 2^k-th sample (by index: the
 *  samples are a random draw) takes part, the same estimate of those means at a fraction
 *  of the cost, as PointLevels gives for the input. */
constexpr double kTargetSampleNeighbors = 150.0;

/** \brief The stride 2^k of the sample subset for neighbourhoods of mean_neighbors samples:
 *  the largest power of two that keeps at least kTargetSampleNeighbors of them on average;
 *  1 below twice that (and for a count that is not a number); at most 2^62 for an
 *  infinite count. */
inline std::size_t
subsetStride(double mean_neighbors)
{
  std::size_t stride = 1;
  while (stride < (std::numeric_limits<std::size_t>::max() >> 2) &&
         mean_neighbors / static_cast<double>(2 * stride) >= kTargetSampleNeighbors)
    stride *= 2;
  return stride;
}

/** \brief A fixed pseudo-random rank of an index (splitmix64's finaliser): subsets chosen
 *  by rank are spread evenly over any order of the indices and depend on nothing else. */
inline std::uint64_t
indexRank(int index)
{
  std::uint64_t z = static_cast<std::uint64_t>(static_cast<std::uint32_t>(index)) + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

} // namespace l1skeleton
} // namespace pcl
