/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/common/sample_draw.h> // drawSamples, declared here before
#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/parameters.h>

#include <functional>
#include <string>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
/** \brief Observer of the contraction: samples (internal frame), labels, h, stage, iteration
 *  and whether the call comes at the end of a stage. */
using StateCallback = std::function<void(const Points& samples,
                                         const std::vector<SampleLabel>& labels,
                                         double h,
                                         int stage,
                                         int iteration,
                                         bool end_of_stage)>;

/** \brief Wall time of each phase of skeletonize(), in seconds. */
struct PhaseTimes
{
  double density = 0.0;     //!< density weights (Section 4.3)
  double contraction = 0.0; //!< contraction iterations, Eq. (4) with sigma (Eq. 2)
  double branches = 0.0;    //!< branch detection and tracing, bridges, joints, clean-up
  double graph = 0.0;       //!< graph assembly, clean-up, down-sampling and smoothing
  double recentering = 0.0; //!< re-centering (Section 4.4)
  double total = 0.0;       //!< everything, including sampling and the point map
};

/** \brief What skeletonize() returns: the graph in the internal frame and its attributes. */
struct SkeletonizerResult
{
  Graph graph;                          //!< nodes and edges
  std::vector<double> radius;           //!< per node thickness
  std::vector<SkeletonNodeType> type;   //!< per node type
  std::vector<int> branch;              //!< per node branch (-1 for junctions)
  int num_branches = 0;                 //!< number of branches
  std::vector<int> point_to_node;       //!< per input point its node, -1 for outliers
  double h0 = 0.0;                      //!< initial radius used
  double h_final = 0.0;                 //!< radius of the last stage
  int stages = 0;                       //!< neighbourhood sizes used
  int iterations = 0;                   //!< contraction iterations over all stages
  int samples = 0;                      //!< samples drawn
  PhaseTimes times;                     //!< where the time went
};

/** \brief The whole L1-medial skeleton method on points already in double precision.
 *
 * The non-templated core of pcl::L1MedialSkeleton: random samples, density weights,
 * contraction with growing neighbourhoods, branch tracing, bridges and joints, graph
 * assembly and clean-up, down-sampling and smoothing, re-centering, thickness and the map
 * from input points to nodes.
 * \param[in] points the input points Q (finite; the caller shifts them near the origin)
 * \param[in] search radius/knn search over points, safe for concurrent queries
 * \param[in] params the parameters (validated here)
 * \param[in] observer optional observer of the contraction
 * \param[out] result the skeleton
 * \param[out] error why it failed, when false is returned
 * \return true on success (the skeleton may still be empty if nothing tube-like exists,
 *  in which case error says so and false is returned) */
bool
skeletonize(const Points& points,
            const NeighborSearch& search,
            const Parameters& params,
            const StateCallback& observer,
            SkeletonizerResult& result,
            std::string& error);

} // namespace l1skeleton
} // namespace pcl
