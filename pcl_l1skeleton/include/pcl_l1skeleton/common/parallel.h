/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pcl
{
namespace l1skeleton
{
/** \brief The number of threads to use for a requested count (0: all cores). Every parallel
 *  loop of the library writes per-item results and reduces them serially in a fixed order,
 *  so the result never depends on this number. */
inline int
resolveThreads(int requested)
{
#ifdef _OPENMP
  return requested > 0 ? requested : omp_get_max_threads();
#else
  (void)requested;
  return 1;
#endif
}

} // namespace l1skeleton
} // namespace pcl
