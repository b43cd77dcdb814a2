/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/branches/branch_candidates.h>
#include <pcl_l1skeleton/branches/branch_growth.h>
#include <pcl_l1skeleton/branches/branch_tracing.h>
#include <pcl_l1skeleton/common/parallel.h>
#include <pcl_l1skeleton/common/sample_subset.h>
#include <pcl_l1skeleton/common/uniform_grid.h>
#include <pcl_l1skeleton/contraction/directionality.h>

#include <algorithm>
#include <limits>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// Candidates within this fraction of h from an accepted branch, but stepped over by the
// trace, lie on that branch: they are absorbed rather than left to form a parallel copy.
constexpr double kAbsorbRatio = 0.5;
// Moving samples whose neighbourhood sizes estimate the stride of the PCA's subset.
constexpr std::size_t kStrideProbes = 64;
} // namespace

int
detectBranches(SampleState& s, double h, const Parameters& params)
{
  std::vector<int> members;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.isMoving(i))
      members.push_back(static_cast<int>(i));
  if (members.empty())
    return 0;

  // The moving samples (the others as NaN, never returned), indexed twice: cells of h for
  // the radius queries, finer cells for the k-nearest ones.
  const Points moving = s.positionsWhere([&](std::size_t i) { return s.isMoving(i); });
  UniformGrid grid;
  grid.buildView(moving, h);

  // The PCA reads a subset of the moving samples where their neighbourhoods are crowded
  // (kTargetSampleNeighbors): from a million points, tens of thousands of samples contract
  // onto the skeleton and each has thousands within h. The stride comes from a fixed set
  // of probes, so it does not depend on the threads either.
  const std::size_t probe_step = std::max<std::size_t>(1, members.size() / kStrideProbes);
  std::vector<int> probe_idx;
  std::vector<double> probe_d2;
  double probed = 0.0;
  std::size_t probes = 0;
  for (std::size_t m = 0; m < members.size(); m += probe_step, ++probes) {
    grid.radiusSearch(s.x[static_cast<std::size_t>(members[m])], h, probe_idx, probe_d2);
    probed += static_cast<double>(probe_idx.size()) - 1.0; // less the probe itself
  }
  const std::size_t stride = subsetStride(probed / static_cast<double>(probes));
  Points subset_positions;
  UniformGrid subset;
  if (stride > 1) {
    subset_positions = s.positionsWhere(
        [&](std::size_t i) { return s.isMoving(i) && indexRank(static_cast<int>(i)) % stride == 0; });
    subset.buildView(subset_positions, h);
  }
  const UniformGrid& pca_grid = stride > 1 ? subset : grid;

  // Section 4.2: sigma of the non-branch samples, among themselves.
  // Each sample's PCA is independent of the others': threads change nothing. Late stages
  // have thousands of contracted samples within h, so this loop is worth the threads.
  std::vector<double> sigma(s.size(), 1.0 / 3.0);
  std::vector<Eigen::Vector3d> direction(s.size(), Eigen::Vector3d::UnitX());
  const auto num_members = static_cast<std::ptrdiff_t>(members.size());
  const int nthreads = resolveThreads(params.threads);
  (void)nthreads;
#pragma omp parallel num_threads(nthreads) if (num_members > 256)
  {
    std::vector<int> idx;
    std::vector<double> d2;
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t m = 0; m < num_members; ++m) {
      const int i = members[static_cast<std::size_t>(m)];
      const auto ui = static_cast<std::size_t>(i);
      pca_grid.radiusSearch(s.x[ui], h, idx, d2);
      idx.erase(std::remove(idx.begin(), idx.end(), i), idx.end());
      const Directionality d = computeDirectionality(s.x[ui], s.x, idx, h);
      sigma[ui] = d.sigma;
      direction[ui] = d.direction;
    }
  }
  // The k nearest samples of the smoothing lie far inside h once samples have contracted:
  // a grid of finer cells finds them (exactly, the same answer) without scanning all of
  // the thousands of samples within h.
  UniformGrid nearest_grid;
  nearest_grid.buildView(moving, kNearestCellRatio * h);
  const std::vector<double> smoothed =
      smoothSigma(sigma, members, s.x, nearest_grid, params.sigma_smoothing_k, params.threads);

  std::vector<char> candidate(s.size(), 0);
  for (const int i : members)
    candidate[static_cast<std::size_t>(i)] = smoothed[static_cast<std::size_t>(i)] > params.branch_threshold;

  TracingInput in;
  in.positions = &s.x;
  in.candidate = &candidate;
  in.sigma = &smoothed;
  in.direction = &direction;
  in.search = &grid;
  in.radius = h;
  in.max_cosine = params.tracing_cosine;
  in.min_size = params.min_branch_size;
  in.absorb_radius = kAbsorbRatio * h;
  const TracingResult traced = traceBranches(in);

  for (std::size_t b = 0; b < traced.branches.size(); ++b) {
    const auto& chain = traced.branches[b];
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const auto c = static_cast<std::size_t>(chain[k]);
      s.label[c] = SampleLabel::Branch;
      s.frozen_h[c] = h;
      if (k > 0)
        s.links.link(chain[k - 1], chain[k]);
    }
    for (const int a : traced.absorbed[b]) {
      // The nearest sample of the branch takes over the absorbed sample's links.
      int nearest = chain.front();
      double best = std::numeric_limits<double>::max();
      for (const int c : chain) {
        const double d = (s.x[static_cast<std::size_t>(c)] - s.x[static_cast<std::size_t>(a)]).squaredNorm();
        if (d < best) {
          best = d;
          nearest = c;
        }
      }
      s.links.absorb(a, nearest);
      s.label[static_cast<std::size_t>(a)] = SampleLabel::Removed;
    }
    s.branches.push_back(chain);
  }
  return static_cast<int>(traced.branches.size());
}

} // namespace l1skeleton
} // namespace pcl
