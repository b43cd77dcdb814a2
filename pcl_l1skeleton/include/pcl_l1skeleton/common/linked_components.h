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
/** \brief The connected components of the graph that links points at most link apart
 *  (single-linkage clusters at distance link).
 *
 * Points share a cell of a grid whose cells are at most link across, so each cell is one
 * component from the start, and only pairs of points in different, nearby cells are ever
 * compared, and those only while their cells' components differ: a dense cloud costs a few
 * distance tests per point, where a breadth-first search from every point (one radius query
 * each) costs as many as its neighbourhoods hold.
 * \param[in] points the points (non-finite ones form no link and are components of their own)
 * \param[in] link the largest distance of a link (a non-positive or non-finite link links
 *  nothing)
 * \return per point the smallest index in its component */
std::vector<int>
linkedComponents(const Points& points, double link);

} // namespace l1skeleton
} // namespace pcl
