/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/parameters.h>

#include <pcl/pcl_base.h>
#include <pcl/pcl_macros.h>
#include <pcl/search/search.h>

#include <functional>
#include <string>
#include <vector>

namespace pcl
{
/** \brief Curve skeleton of an unoriented, noisy, incomplete point cloud by the L1-medial
 * skeleton method.
 *
 * Implements H. Huang, S. Wu, D. Cohen-Or, M. Gong, H. Zhang, G. Li, B. Chen,
 * "L1-Medial Skeleton of Point Cloud", ACM Transactions on Graphics 32(4), SIGGRAPH 2013:
 * random samples of the input are contracted onto local L1-medians with conditional
 * repulsion (Eq. 4), with density weights (Section 4.3); branches are detected by the
 * directionality degree sigma (Eq. 2) and traced (Section 4.2); the neighbourhood grows
 * while branch points stay frozen and bridge points link the branches; the branches are
 * down-sampled, smoothed, re-centered by ellipse fitting (Section 4.4), and returned as an
 * explicit graph with junctions, ends, per-node radius and a map from input points to nodes.
 *
 * Every default is the paper's (Table 1) and every distance is relative to the input's
 * bounding-box diagonal d_bb, to h0 or to h, so no rescaling of the input is needed.
 *
 * Usage:
 * \code
 * pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
 * skel.setInputCloud(cloud);
 * pcl::PointCloud<pcl::PointXYZ> nodes;
 * std::vector<pcl::Vertices> edges;
 * skel.compute(nodes, edges);
 * \endcode
 *
 * \note compute() is deterministic: the same input, parameters and seed give the same
 * skeleton whatever the number of threads.
 * \note Non-finite points are ignored. On bad input (no cloud, no finite point, a degenerate
 * bounding box, invalid parameters) compute() reports with PCL_ERROR and returns an empty
 * skeleton.
 */
template <typename PointT>
class L1MedialSkeleton : public PCLBase<PointT>
{
public:
  using Ptr = pcl::shared_ptr<L1MedialSkeleton<PointT>>;
  using ConstPtr = pcl::shared_ptr<const L1MedialSkeleton<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;
  using KdTree = pcl::search::Search<PointT>;
  using KdTreePtr = typename KdTree::Ptr;
  /** \brief Called after each contraction iteration and after each stage. */
  using Observer = std::function<void(const ContractionState&)>;

  using PCLBase<PointT>::input_;
  using PCLBase<PointT>::indices_;
  using PCLBase<PointT>::initCompute;
  using PCLBase<PointT>::deinitCompute;

  L1MedialSkeleton() = default;
  ~L1MedialSkeleton() override = default;

  /** \brief Compute the skeleton graph.
   * \param[out] nodes skeleton nodes, in the frame of the input
   * \param[out] edges undirected edges, each a pcl::Vertices with two node indices
   * \return true on success; false (with PCL_ERROR and empty outputs) on bad input */
  bool
  compute(pcl::PointCloud<pcl::PointXYZ>& nodes, std::vector<pcl::Vertices>& edges);

  /** \brief Compute the skeleton graph with its per-node attributes (branch, type, radius)
   *  and the map from input points to nodes.
   * \return true on success; false (with PCL_ERROR and an empty skeleton) on bad input */
  bool
  compute(CurveSkeleton& skeleton);

  /** \brief Provide the search method used for neighbourhood queries over the input cloud
   *  (for instance a pcl::search::KdTree or pcl::search::Octree). compute() calls its
   *  setInputCloud with the input and the indices.
   *  It answers the queries of the stage set-up (neighbourhood sizes), the graph phase
   *  (local radii, inside tests, tips) and the re-centering. The passes that query around
   *  every input point or sample, many times over (density weights, contraction, surface
   *  contacts), read grids of the method's own, whatever search is given.
   *  When none is given, compute() uses the library's own search: uniform grids over a
   *  double-precision copy of the points, which return exactly the same neighbours as a
   *  KdTree and are several times faster for fixed-radius queries.
   *  PCL's searches work in float, where squared distances overflow beyond 1.8e19 and a
   *  KdTree's cells beyond half float's range: with one injected, compute() refuses a
   *  cloud whose bounding box diagonal exceeds 2^60 (about 1.2e18) or whose coordinates
   *  exceed 2^126 (about 8.5e37), which the library's own search takes. */
  inline void
  setSearchMethod(const KdTreePtr& tree)
  {
    tree_ = tree;
  }
  /** \brief The search method given by setSearchMethod (null when none was given). */
  inline KdTreePtr
  getSearchMethod() const
  {
    return tree_;
  }

  /** \brief mu of Eq. (4), the strength of the conditional repulsion, in [0, 0.5). Default 0.35. */
  inline void
  setMu(double mu)
  {
    params_.mu = mu;
  }
  inline double
  getMu() const
  {
    return params_.mu;
  }

  /** \brief Initial neighbourhood radius h0 in input units; 0 (default) selects
   *  h0 = factor * d_bb / cbrt(|Q|) (Table 1). */
  inline void
  setInitialRadius(double h0)
  {
    params_.initial_radius = h0;
  }
  inline double
  getInitialRadius() const
  {
    return params_.initial_radius;
  }

  /** \brief The factor c of the automatic h0 = c d_bb / cbrt(|Q|). Default 2 (Table 1); 1 for
   *  fine structures (Fig. 13). */
  inline void
  setInitialRadiusFactor(double factor)
  {
    params_.initial_radius_factor = factor;
  }
  inline double
  getInitialRadiusFactor() const
  {
    return params_.initial_radius_factor;
  }

  /** \brief Radius growth per stage as a ratio of h0: dh = ratio * h0. Default 0.5 (Table 1). */
  inline void
  setRadiusGrowthRatio(double ratio)
  {
    params_.growth_ratio = ratio;
  }
  inline double
  getRadiusGrowthRatio() const
  {
    return params_.growth_ratio;
  }

  /** \brief Floor on the relative radius growth per stage: h_{k+1} >= (1 + growth) h_k.
   *  Default 0.25, which keeps the paper's first four radii (h0 to 2.5 h0) and grows h by a
   *  quarter after them; 0 gives the paper's h_k = h0 + k dh throughout. */
  inline void
  setMinRelativeRadiusGrowth(double growth)
  {
    params_.min_relative_growth = growth;
  }
  inline double
  getMinRelativeRadiusGrowth() const
  {
    return params_.min_relative_growth;
  }

  /** \brief Support of the density weights as a ratio of h0: h_d = ratio * h0. Default 0.5. */
  inline void
  setDensityRadiusRatio(double ratio)
  {
    params_.density_radius_ratio = ratio;
  }
  inline double
  getDensityRadiusRatio() const
  {
    return params_.density_radius_ratio;
  }

  /** \brief K: sigma is smoothed over the K nearest samples before branch detection. Default 5;
   *  where the minimum sample count adds samples, up to 2K (pcl::l1skeleton::sigmaSmoothingK). */
  inline void
  setSigmaSmoothingK(int k)
  {
    params_.sigma_smoothing_k = k;
  }
  inline int
  getSigmaSmoothingK() const
  {
    return params_.sigma_smoothing_k;
  }

  /** \brief Smoothed sigma above which a sample is a branch candidate, in (1/3, 1). Default 0.9. */
  inline void
  setBranchThreshold(double threshold)
  {
    params_.branch_threshold = threshold;
  }
  inline double
  getBranchThreshold() const
  {
    return params_.branch_threshold;
  }

  /** \brief Tracing straightness: the next sample is accepted while
   *  cos(angle(x_i x_{i-1}, x_i x_{i+1})) <= value, in [-1, 0). Default -0.9. */
  inline void
  setTracingCosine(double value)
  {
    params_.tracing_cosine = value;
  }
  inline double
  getTracingCosine() const
  {
    return params_.tracing_cosine;
  }

  /** \brief Minimum number of samples of a traced branch. Default 5. */
  inline void
  setMinBranchSize(int size)
  {
    params_.min_branch_size = size;
  }
  inline int
  getMinBranchSize() const
  {
    return params_.min_branch_size;
  }

  /** \brief Number of samples; 0 (default) uses the sample ratio. */
  inline void
  setSampleCount(int count)
  {
    params_.sample_count = count;
  }
  inline int
  getSampleCount() const
  {
    return params_.sample_count;
  }

  /** \brief Fraction of the input drawn as samples when the sample count is 0, up to
   *  40,000 points; above, the samples grow as |Q|^(2/3) (as many per neighbourhood of h0
   *  as at 40,000 points). Default 0.05. */
  inline void
  setSampleRatio(double ratio)
  {
    params_.sample_ratio = ratio;
  }
  inline double
  getSampleRatio() const
  {
    return params_.sample_ratio;
  }

  /** \brief Lower bound on the number of samples drawn by ratio (capped by the input size).
   *  Default 2000: it raises the paper's 5% below 40,000 points. */
  inline void
  setMinSampleCount(int count)
  {
    params_.min_sample_count = count;
  }
  inline int
  getMinSampleCount() const
  {
    return params_.min_sample_count;
  }

  /** \brief Cap on the contraction iterations at one neighbourhood size. Default 20. */
  inline void
  setMaxIterationsPerStage(int iterations)
  {
    params_.max_iterations_per_stage = iterations;
  }
  inline int
  getMaxIterationsPerStage() const
  {
    return params_.max_iterations_per_stage;
  }

  /** \brief A stage ends when the mean step of Eq. (4) per iteration is below
   *  tolerance * h. */
  inline void
  setConvergenceTolerance(double tolerance)
  {
    params_.convergence_tolerance = tolerance;
  }
  inline double
  getConvergenceTolerance() const
  {
    return params_.convergence_tolerance;
  }

  /** \brief Over-relaxation omega in [1, 2) of the contraction step: each iteration moves a
   *  sample omega times the step of Eq. (4). 1 is the paper's iteration. Default 1.5. */
  inline void
  setRelaxation(double omega)
  {
    params_.relaxation = omega;
  }
  inline double
  getRelaxation() const
  {
    return params_.relaxation;
  }

  /** \brief Cap on the number of neighbourhood sizes. Default 60. */
  inline void
  setMaxStages(int stages)
  {
    params_.max_stages = stages;
  }
  inline int
  getMaxStages() const
  {
    return params_.max_stages;
  }

  /** \brief Density weighting of the input points (Section 4.3). Default on. */
  inline void
  setDensityWeighting(bool enabled)
  {
    params_.density_weighting = enabled;
  }
  inline bool
  getDensityWeighting() const
  {
    return params_.density_weighting;
  }

  /** \brief Re-centering by ellipse fitting (Section 4.4). Default on. Off, the skeleton
   *  also skips the join of its pieces whose re-centred ends face each other
   *  (joinFacingPieces), which needs the ends on their axes. */
  inline void
  setRecentering(bool enabled)
  {
    params_.recentering = enabled;
  }
  inline bool
  getRecentering() const
  {
    return params_.recentering;
  }

  /** \brief Attraction weight: the paper's L1-median (default) or a Gaussian mean. */
  inline void
  setAttractionWeight(l1skeleton::AttractionWeight weight)
  {
    params_.attraction_weight = weight;
  }
  inline l1skeleton::AttractionWeight
  getAttractionWeight() const
  {
    return params_.attraction_weight;
  }

  /** \brief Seed of the random sampling. Default 0. */
  inline void
  setSeed(std::uint64_t seed)
  {
    params_.seed = seed;
  }
  inline std::uint64_t
  getSeed() const
  {
    return params_.seed;
  }

  /** \brief Number of threads; 0 (default) uses all cores. The result does not depend on it. */
  inline void
  setNumberOfThreads(int threads)
  {
    params_.threads = threads;
  }
  inline int
  getNumberOfThreads() const
  {
    return params_.threads;
  }

  /** \brief All parameters at once. */
  inline void
  setParameters(const l1skeleton::Parameters& params)
  {
    params_ = params;
  }
  inline const l1skeleton::Parameters&
  getParameters() const
  {
    return params_;
  }

  /** \brief Hook called after each contraction iteration and each stage (for viewers). */
  inline void
  setObserver(const Observer& observer)
  {
    observer_ = observer;
  }
  inline const Observer&
  getObserver() const
  {
    return observer_;
  }

protected:
  /** \brief Class name for messages. */
  inline const std::string&
  getClassName() const
  {
    return name_;
  }

  l1skeleton::Parameters params_;
  KdTreePtr tree_;
  Observer observer_;
  std::string name_ = "L1MedialSkeleton";
};

} // namespace pcl

#if defined(PCL_NO_PRECOMPILE) || defined(PCL_L1SKELETON_NO_PRECOMPILE)
// A custom point type also needs PCL's own templates (PCLBase, the KdTree search) compiled
// for it; with PCL_NO_PRECOMPILE PCL's headers include them themselves.
#if !defined(PCL_NO_PRECOMPILE)
#include <pcl/impl/pcl_base.hpp>
#include <pcl/kdtree/impl/kdtree_flann.hpp>
#include <pcl/search/impl/kdtree.hpp>
#include <pcl/search/impl/search.hpp>
#endif
#include <pcl_l1skeleton/impl/l1_medial_skeleton.hpp>
#endif
