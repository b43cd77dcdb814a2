/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/contraction/point_levels.h>
#include <pcl_l1skeleton/common/parallel.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// No level is made with fewer points than this: below it a level would not describe the
// shape, whatever h.
constexpr std::size_t kMinLevelPoints = 2000;
// Positions probed to estimate the neighbourhood size of a level.
constexpr std::size_t kProbes = 64;
} // namespace

PointLevels::PointLevels(const Points& points,
                         const std::vector<double>& weights,
                         const NeighborSearch& search,
                         std::uint64_t seed)
  : base_(points), base_weights_(weights), base_search_(search)
{
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  for (std::size_t i = order.size(); i > 1; --i)
    std::swap(order[i - 1], order[static_cast<std::size_t>(rng() % i)]);
  for (std::size_t size = points.size() / 2, k = 1; size >= kMinLevelPoints; size /= 2, ++k) {
    // The first points of the permutation, in input order so that sums run in a fixed order.
    std::vector<int> chosen(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(size));
    std::sort(chosen.begin(), chosen.end());
    Points level;
    std::vector<double> w;
    level.reserve(size);
    w.reserve(size);
    const double scale = std::ldexp(1.0, static_cast<int>(k));
    for (const int j : chosen) {
      level.push_back(points[static_cast<std::size_t>(j)]);
      w.push_back(scale * (weights.empty() ? 1.0 : weights[static_cast<std::size_t>(j)]));
    }
    points_.push_back(std::move(level));
    weights_.push_back(std::move(w));
  }
}

int
PointLevels::levelFor(const Points& positions, double h, double target_neighbors, int threads) const
{
  if (positions.empty() || points_.empty())
    return 0;
  const std::size_t step = std::max<std::size_t>(1, positions.size() / kProbes);
  const auto probes = static_cast<std::ptrdiff_t>((positions.size() + step - 1) / step);
  // At a late stage of a million-point scan a probe's ball holds a tenth of the input: the
  // probes are counted (a grid counts the cells wholly inside without reading their points)
  // in parallel, and the counts (integers) add up the same in any order.
  std::vector<std::size_t> count(static_cast<std::size_t>(probes), 0);
#pragma omp parallel for num_threads(resolveThreads(threads)) schedule(dynamic, 1) if (probes > 1)
  for (std::ptrdiff_t k = 0; k < probes; ++k)
    count[static_cast<std::size_t>(k)] = base_search_.radiusCount(positions[static_cast<std::size_t>(k) * step], h);
  double total = 0.0;
  for (const std::size_t c : count)
    total += static_cast<double>(c);
  const double mean = total / static_cast<double>(probes);
  if (!(mean > target_neighbors))
    return 0;
  const int k = static_cast<int>(std::floor(std::log2(mean / target_neighbors)));
  return std::min(std::max(k, 0), levels() - 1);
}

} // namespace l1skeleton
} // namespace pcl
