/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/branches/branch_growth.h>
#include <pcl_l1skeleton/common/parallel.h>
#include <pcl_l1skeleton/common/uniform_grid.h>

#include <cmath>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// A sample is "along" a branch end when the angle between the end's outward direction and
// the end-to-sample vector is below 45 degrees.
const double kAheadCosine = std::sqrt(0.5);
// A non-branch sample within this fraction of h from a branch sample is beside that branch
// unless it is ahead of an end; the outward direction of an end is taken over the same
// span, so that it is a direction at the scale of the test.
constexpr double kBesideRatio = 0.5;
} // namespace

int
removeStraySamples(SampleState& s, double h, int threads)
{
  // Where each branch sample sits in its chain: ends get an outward direction.
  std::vector<Eigen::Vector3d> outward(s.size(), Eigen::Vector3d::Zero());
  for (const auto& chain : s.branches) {
    if (chain.size() < 2)
      continue;
    outward[static_cast<std::size_t>(chain.front())] = branchEndDirection(s, chain, true, kBesideRatio * h);
    outward[static_cast<std::size_t>(chain.back())] = branchEndDirection(s, chain, false, kBesideRatio * h);
  }

  // Fine cells: the test below needs only the nearest other sample (a radius query of h
  // would return thousands).
  UniformGrid all, branch;
  all.build(s.positionsWhere([&](std::size_t i) { return !s.isRemoved(i); }), kNearestCellRatio * h);
  branch.build(s.positionsWhere([&](std::size_t i) { return s.label[i] == SampleLabel::Branch; }),
               0.5 * h);
  // Each sample is judged on the same state, so the loop runs in parallel and the verdicts
  // do not depend on the threads.
  std::vector<char> doomed(s.size(), 0);
  const auto n = static_cast<std::ptrdiff_t>(s.size());
  const int nthreads = resolveThreads(threads);
  (void)nthreads;
#pragma omp parallel num_threads(nthreads) if (n > 1024)
  {
    std::vector<int> idx;
    std::vector<double> d2;
#pragma omp for schedule(dynamic, 256)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (s.label[i] != SampleLabel::NonBranch)
        continue; // bridges carry links and are never dropped here
      // Itself and its nearest other sample: alone when that one is beyond h (or absent).
      all.nearestKSearch(s.x[i], 2, idx, d2);
      if (idx.size() <= 1 || d2[1] > h * h) {
        doomed[i] = 1;
        continue;
      }
      branch.nearestKSearch(s.x[i], 1, idx, d2);
      if (idx.empty() || d2[0] > kBesideRatio * kBesideRatio * h * h)
        continue;
      const auto p = static_cast<std::size_t>(idx[0]);
      const Eigen::Vector3d offset = s.x[i] - s.x[p];
      const bool ahead_of_end =
          !outward[p].isZero() && offset.dot(outward[p]) > kAheadCosine * offset.norm();
      if (!ahead_of_end)
        doomed[i] = 1;
    }
  }
  // Decided on the same state for all, then applied: the order of samples does not matter.
  int removed = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (doomed[i]) {
      s.label[i] = SampleLabel::Removed;
      ++removed;
    }
  return removed;
}

} // namespace l1skeleton
} // namespace pcl
