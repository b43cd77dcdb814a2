/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/graph/link_graph.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief The samples X of the method and what the algorithm knows about them. */
struct SampleState
{
  Points x;                       //!< positions (internal frame)
  std::vector<SampleLabel> label; //!< non-branch, branch, bridge or removed
  LinkGraph links;                //!< branch chains, bridges and joints
  /** \brief Ordered samples of every traced branch; a chain's samples stay Branch. */
  std::vector<std::vector<int>> branches;
  /** \brief Per sample: the radius h at which it was frozen (0 while it moves). Later
   *  steps use it as the scale of the sample's neighbourhood. */
  std::vector<double> frozen_h;
  /** \brief Per sample: it stands for this many samples of the draw (a power of two, 1 at
   *  the start), after the thinning of crowded neighbourhoods (thinCrowdedSamples). */
  std::vector<std::uint64_t> keep_stride;

  explicit SampleState(const Points& positions = {})
    : x(positions)
    , label(positions.size(), SampleLabel::NonBranch)
    , links(positions.size())
    , frozen_h(positions.size(), 0.0)
    , keep_stride(positions.size(), 1)
  {}

  std::size_t
  size() const
  {
    return x.size();
  }

  /** \brief True for the samples that still contract (non-branch and bridge). */
  bool
  isMoving(std::size_t i) const
  {
    return label[i] == SampleLabel::NonBranch || label[i] == SampleLabel::Bridge;
  }

  bool
  isRemoved(std::size_t i) const
  {
    return label[i] == SampleLabel::Removed;
  }

  /** \brief Positions with the samples that fail keep(i) replaced by NaN, for grids that
   *  must only return some samples. */
  template <typename Keep>
  Points
  positionsWhere(Keep keep) const
  {
    Points out(x.size(), Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
    for (std::size_t i = 0; i < x.size(); ++i)
      if (keep(i))
        out[i] = x[i];
    return out;
  }
};

} // namespace l1skeleton
} // namespace pcl
