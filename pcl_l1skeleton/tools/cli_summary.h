/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * Counts that the pcl_l1_skeleton tool reports about a skeleton graph.
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>

#include <cstddef>

namespace pcl
{
namespace l1skeleton
{
namespace cli
{
/** \brief Size and topology of a skeleton graph. */
struct SkeletonSummary
{
  std::size_t nodes = 0;      //!< #V
  std::size_t edges = 0;      //!< #E
  int branches = 0;           //!< CurveSkeleton::num_branches
  std::size_t junctions = 0;  //!< nodes of type Junction
  std::size_t ends = 0;       //!< nodes of type End
  std::size_t components = 0; //!< connected components C (isolated nodes count)
  long long loops = 0;        //!< independent cycles, the cycle rank E - V + C
};

/** \brief Count the nodes, edges, junctions, ends, components and loops of a skeleton.
 * \param[in] skeleton a graph whose edges join valid node indices (as compute() returns)
 * \return the counts; junctions and ends come from node_type (degrees when it is empty) */
SkeletonSummary
summarize(const CurveSkeleton& skeleton);

} // namespace cli
} // namespace l1skeleton
} // namespace pcl
