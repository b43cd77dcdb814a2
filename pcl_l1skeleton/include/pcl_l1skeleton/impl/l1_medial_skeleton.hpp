/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/common/grid_search.h>
#include <pcl_l1skeleton/impl/pcl_search_adapter.hpp>
#include <pcl_l1skeleton/l1_medial_skeleton.h>
#include <pcl_l1skeleton/skeletonizer.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace pcl
{
template <typename PointT>
bool
L1MedialSkeleton<PointT>::compute(pcl::PointCloud<pcl::PointXYZ>& nodes,
                                  std::vector<pcl::Vertices>& edges)
{
  CurveSkeleton skeleton;
  const bool ok = compute(skeleton);
  nodes = std::move(skeleton.nodes);
  edges = std::move(skeleton.edges);
  return ok;
}

template <typename PointT>
bool
L1MedialSkeleton<PointT>::compute(CurveSkeleton& skeleton)
{
  skeleton.clear();
  if (!initCompute()) {
    PCL_ERROR("[pcl::%s::compute] No input cloud given.\n", getClassName().c_str());
    return false;
  }
  const std::string bad = params_.validate();
  if (!bad.empty()) {
    PCL_ERROR("[pcl::%s::compute] Invalid parameter: %s.\n", getClassName().c_str(), bad.c_str());
    deinitCompute();
    return false;
  }
  if (input_->empty()) {
    PCL_ERROR("[pcl::%s::compute] The input cloud is empty.\n", getClassName().c_str());
    deinitCompute();
    return false;
  }
  if (indices_->empty()) {
    PCL_ERROR("[pcl::%s::compute] The indices are empty: there is no point to skeletonize.\n",
              getClassName().c_str());
    deinitCompute();
    return false;
  }

  // The used points: indices in range, each once, finite. Shifted to the centre of their
  // bounding box and kept in double, so far-from-origin clouds keep their precision.
  const std::size_t cloud_size = input_->size();
  std::vector<int> compact_of_input(cloud_size, -1);
  std::vector<pcl::index_t> used;
  used.reserve(indices_->size());
  std::size_t out_of_range = 0, repeated = 0;
  for (const auto j : *indices_) {
    if (j < 0 || static_cast<std::size_t>(j) >= cloud_size) {
      ++out_of_range;
      continue;
    }
    if (compact_of_input[static_cast<std::size_t>(j)] != -1) {
      ++repeated;
      continue;
    }
    compact_of_input[static_cast<std::size_t>(j)] = -2; // seen
    if (pcl::isFinite((*input_)[static_cast<std::size_t>(j)]))
      used.push_back(j);
  }
  if (out_of_range > 0) {
    PCL_ERROR("[pcl::%s::compute] %zu of the %zu indices are out of range for a cloud of %zu "
              "points.\n",
              getClassName().c_str(), out_of_range, indices_->size(), cloud_size);
    deinitCompute();
    return false;
  }
  if (repeated > 0)
    PCL_WARN("[pcl::%s::compute] %zu repeated indices ignored.\n", getClassName().c_str(), repeated);
  std::fill(compact_of_input.begin(), compact_of_input.end(), -1);
  if (used.empty()) {
    PCL_ERROR("[pcl::%s::compute] The cloud has no finite point to skeletonize.\n",
              getClassName().c_str());
    deinitCompute();
    return false;
  }

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (const auto j : used) {
    const auto& p = (*input_)[static_cast<std::size_t>(j)];
    const Eigen::Vector3d v(p.x, p.y, p.z);
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3d offset = 0.5 * (lo + hi);
  l1skeleton::Points points;
  points.reserve(used.size());
  for (std::size_t c = 0; c < used.size(); ++c) {
    const auto& p = (*input_)[static_cast<std::size_t>(used[c])];
    points.emplace_back(Eigen::Vector3d(p.x, p.y, p.z) - offset);
    compact_of_input[static_cast<std::size_t>(used[c])] = static_cast<int>(c);
  }

  // The injected search answers over the user's cloud; without one, the library's grids
  // answer the same queries over the shifted double-precision copy, several times faster
  // for the many fixed-radius queries of the contraction (tested equal to a KdTree).
  // PCL's searches work in float: over a larger cloud their squared distances overflow
  // (and they find no neighbours), and beyond half float's range the KdTree's build
  // overflows and asserts. The library's own search works in double and takes such clouds.
  const double diagonal = (hi - lo).norm();
  std::unique_ptr<l1skeleton::NeighborSearch> search;
  if (tree_ && !l1skeleton::injectedSearchCanHold(lo, hi)) {
    PCL_ERROR("[pcl::%s::compute] The cloud (bounding box diagonal %g, largest coordinate %g) "
              "is too large for the injected search method: PCL's searches work in float, "
              "where squared distances overflow beyond 1.8e19 and the KdTree's cells beyond "
              "half float's range; leave the search method unset (the library's own search "
              "works in double) or rescale the cloud (diagonal at most %g, coordinates at "
              "most %g).\n",
              getClassName().c_str(), diagonal, l1skeleton::largestCoordinate(lo, hi),
              l1skeleton::kMaxInjectedSearchExtent,
              l1skeleton::kMaxInjectedSearchCoordinate);
    deinitCompute();
    return false;
  }
  if (tree_) {
    tree_->setSortedResults(false);
    tree_->setInputCloud(input_, pcl::make_shared<const pcl::Indices>(used.begin(), used.end()));
    search = std::make_unique<l1skeleton::PclSearchAdapter<PointT>>(tree_, points, compact_of_input, offset);
  }
  else {
    const double spacing = diagonal / std::cbrt(static_cast<double>(points.size()));
    search = std::make_unique<l1skeleton::GridSearch>(points, 0.25 * spacing);
    // Only the adapter maps the user's indices back; the grid's peak is a million points'
    // worth of memory lower without the map.
    std::vector<int>().swap(compact_of_input);
  }

  l1skeleton::StateCallback forward;
  pcl::PointCloud<pcl::PointXYZ> shown;
  if (observer_)
    forward = [&](const l1skeleton::Points& x, const std::vector<SampleLabel>& labels, double h,
                  int stage, int iteration, bool end_of_stage) {
      shown.resize(x.size());
      for (std::size_t i = 0; i < x.size(); ++i) {
        const Eigen::Vector3d u = x[i] + offset;
        shown[i].x = static_cast<float>(u.x());
        shown[i].y = static_cast<float>(u.y());
        shown[i].z = static_cast<float>(u.z());
      }
      ContractionState state;
      state.samples = &shown;
      state.labels = &labels;
      state.h = h;
      state.stage = stage;
      state.iteration = iteration;
      state.end_of_stage = end_of_stage;
      observer_(state);
    };

  l1skeleton::SkeletonizerResult result;
  std::string error;
  if (!l1skeleton::skeletonize(points, *search, params_, forward, result, error)) {
    PCL_ERROR("[pcl::%s::compute] %s.\n", getClassName().c_str(), error.c_str());
    deinitCompute();
    return false;
  }

  // The search and the double copy of the points serve the method only: released before
  // the output is built, so that the output's per-point map does not add to their peak.
  search.reset();
  std::vector<int>().swap(compact_of_input);
  l1skeleton::Points().swap(points);

  const auto& g = result.graph;
  // The output is float: a cloud that spans nearly float's whole range (coordinates near
  // 3e38) can have nodes or radii beyond it, which would come out infinite.
  constexpr double float_max = std::numeric_limits<float>::max();
  bool fits = true;
  for (std::size_t v = 0; v < g.nodes.size() && fits; ++v)
    fits = (g.nodes[v] + offset).cwiseAbs().maxCoeff() <= float_max &&
           std::abs(result.radius[v]) <= float_max;
  if (!fits) {
    PCL_ERROR("[pcl::%s::compute] The skeleton does not fit in float coordinates: the cloud "
              "spans %g units, too close to the float range.\n",
              getClassName().c_str(), (hi - lo).norm());
    deinitCompute();
    return false;
  }
  skeleton.nodes.resize(g.nodes.size());
  for (std::size_t v = 0; v < g.nodes.size(); ++v) {
    const Eigen::Vector3d u = g.nodes[v] + offset;
    skeleton.nodes[v].x = static_cast<float>(u.x());
    skeleton.nodes[v].y = static_cast<float>(u.y());
    skeleton.nodes[v].z = static_cast<float>(u.z());
  }
  // pcl::Vertices holds uint32_t before PCL 1.11 and pcl::index_t after. Named through an
  // object: clang rejects decltype(pcl::Vertices::vertices) inside a member of a template.
  using VertexIndex = typename decltype(pcl::Vertices{}.vertices)::value_type;
  skeleton.edges.resize(g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e)
    skeleton.edges[e].vertices = {static_cast<VertexIndex>(g.edges[e][0]),
                                  static_cast<VertexIndex>(g.edges[e][1])};
  skeleton.node_branch = result.branch;
  skeleton.node_type = result.type;
  skeleton.node_radius.assign(result.radius.begin(), result.radius.end());
  skeleton.num_branches = result.num_branches;
  skeleton.point_to_node.assign(cloud_size, -1);
  for (std::size_t c = 0; c < used.size(); ++c)
    skeleton.point_to_node[static_cast<std::size_t>(used[c])] = result.point_to_node[c];

  deinitCompute();
  return true;
}

} // namespace pcl

#define PCL_INSTANTIATE_L1MedialSkeleton(T) template class pcl::L1MedialSkeleton<T>;
