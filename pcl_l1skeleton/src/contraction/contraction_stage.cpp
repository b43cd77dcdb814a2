/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/parallel.h>
#include <pcl_l1skeleton/common/sample_subset.h>
#include <pcl_l1skeleton/contraction/contraction_stage.h>
#include <pcl_l1skeleton/contraction/directionality.h>
#include <pcl_l1skeleton/contraction/packed_cloud.h>
#include <pcl_l1skeleton/contraction/packed_kernels.h>
#include <pcl_l1skeleton/contraction/sample_thinning.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// Each moving sample keeps the runs of input points within (1 + kNeighborMargin) h of where
// they were looked up, and looks them up again only once it has moved more than
// kNeighborMargin h from there: samples move a few thousandths of h per iteration, so one
// query serves many iterations, and the points within h are still exactly those of a
// fresh query (the kernels test every entry against h).
constexpr double kNeighborMargin = 0.08;
// Cells of the input grid of a stage, as a fraction of h: rows clipped to the ball then read
// little more than the ball itself.
constexpr double kInputCellRatio = 0.25;
// Cells of the sample grid, rebuilt every iteration (the samples move).
constexpr double kSampleCellRatio = 0.5;

struct InputRuns
{
  Eigen::Vector3d anchor = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::vector<UniformGrid::Run> runs;
};

/** The positions in moving, ordered by the cell (of the given size) that their samples lie
 *  in: consecutive samples then read the same input points and grid cells, which stay in
 *  cache. Only the order of the work changes, never a sample's sums. */
std::vector<std::size_t>
spatialOrder(const SampleState& samples, const std::vector<int>& moving, double cell)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  for (const int i : moving)
    lo = lo.cwiseMin(samples.x[static_cast<std::size_t>(i)]);
  std::vector<std::array<std::int64_t, 3>> key(moving.size());
  for (std::size_t m = 0; m < moving.size(); ++m)
    for (int axis = 0; axis < 3; ++axis) {
      // Clamped: a far-off sample must not overflow the key (its place matters little),
      // and a non-finite one goes first.
      const double c = (samples.x[static_cast<std::size_t>(moving[m])][axis] - lo[axis]) / cell;
      key[m][static_cast<std::size_t>(axis)] = c >= 0.0 ? static_cast<std::int64_t>(std::min(c, 1e15)) : 0;
    }
  std::vector<std::size_t> order(moving.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;
  });
  return order;
}

/** The entries of v whose keep flag is set, in order (v and keep are parallel). */
template <typename T>
void
keepWhere(const std::vector<char>& keep, std::vector<T>& v)
{
  std::size_t kept = 0;
  for (std::size_t m = 0; m < v.size(); ++m)
    if (keep[m]) {
      if (kept != m) // an element moved onto itself (a neighbour list) would be left empty
        v[kept] = std::move(v[m]);
      ++kept;
    }
  v.resize(kept);
}
} // namespace

int
contractAtRadius(const Points& points,
                 const std::vector<double>& weights,
                 SampleState& samples,
                 double h,
                 const Parameters& params,
                 const IterationCallback& on_iteration,
                 bool thin_crowded_samples)
{
  std::vector<int> moving;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (samples.isMoving(i))
      moving.push_back(static_cast<int>(i));
  if (moving.empty())
    return 0;

  const int nthreads = resolveThreads(params.threads);
  (void)nthreads;
  PackedCloud input;
  input.build(points, weights, kInputCellRatio * h);
  std::vector<InputRuns> input_runs(moving.size());
  std::vector<Eigen::Vector3d> next(moving.size());
  std::vector<double> moved(moving.size());
  PackedCloud others;
  std::vector<int> sample_count(moving.size(), 0);
  std::vector<std::size_t> order = spatialOrder(samples, moving, h);
  std::size_t stride = 1; // every stride-th sample takes part in the sample sums
  int iteration = 0;
  while (iteration < params.max_iterations_per_stage) {
    ++iteration;
    // Removed samples (and those left out by the stride) are NaN here, which the grid
    // leaves out.
    others.build(samples.positionsWhere([&](std::size_t i) {
      return !samples.isRemoved(i) && i % stride == 0;
    }),
                 {}, kSampleCellRatio * h);
    const auto n = static_cast<std::ptrdiff_t>(moving.size());
#pragma omp parallel num_threads(nthreads) if (n > 64)
    {
      std::vector<UniformGrid::Run> sample_runs, scratch_runs;
#pragma omp for schedule(dynamic, 16)
      for (std::ptrdiff_t k = 0; k < n; ++k) {
        const std::size_t m = order[static_cast<std::size_t>(k)];
        const auto i = static_cast<std::size_t>(moving[m]);
        const Eigen::Vector3d& x = samples.x[i];
        InputRuns& cache = input_runs[m];
        const double margin = kNeighborMargin * h;
        // A sliver of slack for the rounding of the stored coordinates.
        if (!((x - cache.anchor).norm() <= 0.99 * margin)) {
          // Into a scratch list, then copied at its exact size: the lists of all moving
          // samples are kept through the stage (50,000 lists of ~60 runs at 1M points), and
          // one grown in place can hold up to twice what it needs. Refreshes are rare (a
          // sample moves 0.08 h first), so the allocation costs little.
          input.grid().radiusRuns(x, h + margin, scratch_runs);
          cache.runs = std::vector<UniformGrid::Run>(scratch_runs.begin(), scratch_runs.end());
          cache.anchor = x;
        }
        const AttractionSums a = packedAttraction(input, cache.runs, x, h, params.attraction_weight);
        Eigen::Vector3d y = x; // nothing to contract onto: the sample waits for a larger h
        // No count from an earlier iteration may steer the stride of the next one.
        sample_count[m] = 0;
        if (a.total > 0.0) {
          others.grid().radiusRuns(x, h, sample_runs);
          const SampleSums b = packedSampleSums(others, sample_runs, x, static_cast<int>(i), h);
          sample_count[m] = b.neighbors;
          // sigma_i^k of Eq. (2) at the current iterate, then Eq. (4).
          const double sigma = sigmaFromCovariance(b.covariance, h);
          y = x + a.offset / a.total;
          if (b.total > 0.0)
            y += params.mu * sigma * (b.offset / b.total);
        }
        // Over-relaxed (Parameters::relaxation): the same fixed points as Eq. (4), reached
        // in fewer iterations, since the steps of Eq. (4) shrink as a sample nears its local
        // L1-median. The convergence test reads the step of Eq. (4) itself: the residual of
        // its fixed-point equation, whatever the relaxation.
        next[m] = params.relaxation == 1.0 ? y : x + params.relaxation * (y - x);
        moved[m] = (y - x).norm();
      }
    }
    for (std::size_t m = 0; m < moving.size(); ++m)
      samples.x[static_cast<std::size_t>(moving[m])] = next[m];
    // The first iteration of a stage reads every sample (stride 1), so its counts are exact:
    // the crowded samples are dropped there, once per stage, and the rest of the stage
    // moves the survivors only.
    if (iteration == 1 && thin_crowded_samples) {
      const std::vector<char> keep =
          thinCrowdedSamples(samples, moving, sample_count, kThinningTarget);
      keepWhere(keep, moving);
      keepWhere(keep, input_runs);
      keepWhere(keep, sample_count);
      keepWhere(keep, moved);
      next.resize(moving.size()); // refilled by every iteration
      order = spatialOrder(samples, moving, h);
      if (moving.empty()) {
        if (on_iteration)
          on_iteration(iteration);
        break;
      }
    }
    double total = 0.0; // serial sums: the same result whatever the thread count
    double neighbors = 0.0;
    for (std::size_t m = 0; m < moving.size(); ++m) {
      total += moved[m];
      neighbors += sample_count[m];
    }
    // The stride of the next iteration, from the full neighbourhood size this one implies.
    const double full = neighbors / static_cast<double>(moving.size()) * static_cast<double>(stride);
    stride = subsetStride(full);
    if (on_iteration)
      on_iteration(iteration);
    if (total / static_cast<double>(moving.size()) < params.convergence_tolerance * h)
      break;
  }
  return iteration;
}

} // namespace l1skeleton
} // namespace pcl
