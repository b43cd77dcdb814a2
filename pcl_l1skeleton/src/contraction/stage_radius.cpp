/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/contraction/stage_radius.h>

#include <algorithm>

namespace pcl
{
namespace l1skeleton
{
double
nextStageRadius(double h, double h0, double dh, double min_relative_growth, int next_stage)
{
  return std::max(h0 + static_cast<double>(next_stage) * dh, (1.0 + min_relative_growth) * h);
}

} // namespace l1skeleton
} // namespace pcl
