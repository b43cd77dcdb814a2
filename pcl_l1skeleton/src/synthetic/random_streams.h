/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

// Internal: the names of the independent random streams (see deriveSeed), in one place so
// that no two steps share one by accident.

#include <cstdint>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace detail
{
constexpr std::uint64_t kSurfaceStream = 1; //!< surface candidates (sampleTubeSurface, makeScan)
constexpr std::uint64_t kViewStream = 2;    //!< azimuth of the viewpoints
constexpr std::uint64_t kDensityStream = 3; //!< direction of the density variation
constexpr std::uint64_t kKeepStream = 4;    //!< keep decisions of the density variation
constexpr std::uint64_t kNoiseStream = 5;   //!< Gaussian noise
constexpr std::uint64_t kOutlierStream = 6; //!< outlier positions
constexpr std::uint64_t kShuffleStream = 7; //!< final order of the points
constexpr std::uint64_t kTreeStream = 8;    //!< the random tree
} // namespace detail
} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
