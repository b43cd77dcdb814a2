/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * Progress lines of the pcl_l1_skeleton tool, from the algorithm's observer hook.
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>

#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace cli
{
/** \brief The progress line of a stage, or an empty string for the calls made after single
 *  iterations (the observer is called after both):
 *  `stage 3: h=0.0412 iterations=12 non-branch=250 branch=40 bridge=2 removed=8`.
 * \param[in] state what L1MedialSkeleton's observer receives
 * \return the line without its newline, or "" when state is not the end of a stage */
std::string
stageLine(const ContractionState& state);

} // namespace cli
} // namespace l1skeleton
} // namespace pcl
