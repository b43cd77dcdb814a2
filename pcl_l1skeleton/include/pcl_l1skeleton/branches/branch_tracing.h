/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>

#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Inputs of branch tracing (Section 4.2). */
struct TracingInput
{
  const Points* positions = nullptr;                   //!< all sample positions
  const std::vector<char>* candidate = nullptr;        //!< per sample: a branch candidate
  const std::vector<double>* sigma = nullptr;          //!< per sample smoothed sigma
  const std::vector<Eigen::Vector3d>* direction = nullptr; //!< per sample principal direction
  const NeighborSearch* search = nullptr;              //!< radius search over positions
  double radius = 0.0;     //!< neighbourhood in which the next sample is looked for (h)
  double max_cosine = -0.9; //!< accept while cos(angle(x_i x_{i-1}, x_i x_{i+1})) <= this
  int min_size = 5;         //!< shorter traces are not branches
  double absorb_radius = 0.0; //!< unused candidates this close to an accepted branch join it
};

/** \brief Result of branch tracing. */
struct TracingResult
{
  std::vector<std::vector<int>> branches; //!< ordered samples of each accepted branch
  /** \brief Per accepted branch: candidates that lie on it (within absorb_radius of its
   *  polyline) but were stepped over; they duplicate the branch. */
  std::vector<std::vector<int>> absorbed;
  std::vector<int> rejected; //!< candidates of traces shorter than min_size
};

/** \brief Trace branches through the candidates (Section 4.2): the candidate of largest sigma
 *  is the seed; from it, the trace follows its principal direction both ways, each time to
 *  the nearest unused candidate within radius that keeps the trace nearly straight,
 *  cos(angle(x_i x_{i-1}, x_i x_{i+1})) <= max_cosine. A trace of at least min_size samples
 *  is a branch; shorter ones are dropped from the candidates. Repeats from the next seed
 *  until every candidate is used. Ties are broken by sample index (deterministic). */
TracingResult
traceBranches(const TracingInput& input);

/** \brief Distance from p to the polyline through the given samples. */
double
distanceToPolyline(const Eigen::Vector3d& p, const Points& positions, const std::vector<int>& chain);

} // namespace l1skeleton
} // namespace pcl
