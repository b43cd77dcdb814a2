/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/branches/branch_tracing.h>
#include <pcl_l1skeleton/common/segment_distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace pcl
{
namespace l1skeleton
{
namespace
{
enum State : char
{
  Free = 0,
  InTrace = 1,
  Used = 2,
  Rejected = 3
};

// Follow the branch from start, entering it along incoming (unit), while candidates that
// keep the trace straight are found. Appends the visited samples (start excluded).
void
traceOneWay(const TracingInput& in,
            int start,
            const Eigen::Vector3d& incoming,
            std::vector<char>& state,
            std::vector<int>& out)
{
  const Points& x = *in.positions;
  std::vector<int> idx;
  std::vector<double> d2;
  int cur = start;
  Eigen::Vector3d back = -incoming; // x_{i-1} - x_i, as a direction
  // Samples closer than this cannot define a direction; they are skipped, not followed.
  const double min_step2 = 1e-12 * in.radius * in.radius;
  for (;;) {
    const Eigen::Vector3d& xc = x[static_cast<std::size_t>(cur)];
    in.search->radiusSearch(xc, in.radius, idx, d2);
    int best = -1;
    double best_d2 = std::numeric_limits<double>::max();
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const int c = idx[k];
      if (state[static_cast<std::size_t>(c)] != Free || !(*in.candidate)[static_cast<std::size_t>(c)])
        continue;
      if (d2[k] <= min_step2)
        continue;
      const Eigen::Vector3d step = x[static_cast<std::size_t>(c)] - xc;
      const double cosine = back.dot(step) / (back.norm() * std::sqrt(d2[k]));
      if (cosine > in.max_cosine)
        continue;
      if (d2[k] < best_d2 || (d2[k] == best_d2 && c < best)) {
        best = c;
        best_d2 = d2[k];
      }
    }
    if (best < 0)
      return;
    state[static_cast<std::size_t>(best)] = InTrace;
    out.push_back(best);
    back = xc - x[static_cast<std::size_t>(best)];
    cur = best;
  }
}

double
distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  double t = 0.0;
  return std::sqrt(pointSegmentSqrDistance(p, a, b, t));
}
} // namespace

double
distanceToPolyline(const Eigen::Vector3d& p, const Points& positions, const std::vector<int>& chain)
{
  if (chain.empty())
    return std::numeric_limits<double>::infinity();
  double best = (p - positions[static_cast<std::size_t>(chain.front())]).norm();
  for (std::size_t k = 1; k < chain.size(); ++k)
    best = std::min(best,
                    distanceToSegment(p,
                                      positions[static_cast<std::size_t>(chain[k - 1])],
                                      positions[static_cast<std::size_t>(chain[k])]));
  return best;
}

TracingResult
traceBranches(const TracingInput& in)
{
  TracingResult result;
  const Points& x = *in.positions;
  const std::size_t n = x.size();
  std::vector<char> state(n, Free);

  std::vector<int> seeds;
  for (std::size_t i = 0; i < n; ++i)
    if ((*in.candidate)[i])
      seeds.push_back(static_cast<int>(i));
  // Largest sigma first; the index breaks ties so that the order never depends on sorting.
  std::sort(seeds.begin(), seeds.end(), [&](int a, int b) {
    const double sa = (*in.sigma)[static_cast<std::size_t>(a)];
    const double sb = (*in.sigma)[static_cast<std::size_t>(b)];
    return sa != sb ? sa > sb : a < b;
  });

  std::vector<int> forward, backward, idx;
  std::vector<double> d2;
  for (const int seed : seeds) {
    if (state[static_cast<std::size_t>(seed)] != Free)
      continue;
    state[static_cast<std::size_t>(seed)] = InTrace;
    const Eigen::Vector3d dir = (*in.direction)[static_cast<std::size_t>(seed)].normalized();
    forward.clear();
    backward.clear();
    traceOneWay(in, seed, dir, state, forward);
    traceOneWay(in, seed, -dir, state, backward);

    std::vector<int> chain(backward.rbegin(), backward.rend());
    chain.push_back(seed);
    chain.insert(chain.end(), forward.begin(), forward.end());

    if (static_cast<int>(chain.size()) < in.min_size) {
      for (const int c : chain) {
        state[static_cast<std::size_t>(c)] = Rejected;
        result.rejected.push_back(c);
      }
      continue;
    }
    for (const int c : chain)
      state[static_cast<std::size_t>(c)] = Used;

    // Free candidates lying on the accepted branch duplicate it: they are absorbed.
    // A point within absorb_radius of a segment is within absorb_radius plus half the
    // segment of one of its ends, so the samples are searched that much further.
    std::vector<int> absorbed;
    double longest = 0.0;
    for (std::size_t k = 1; k < chain.size(); ++k)
      longest = std::max(longest, (x[static_cast<std::size_t>(chain[k])] - x[static_cast<std::size_t>(chain[k - 1])]).norm());
    if (in.absorb_radius > 0.0)
      for (const int c : chain) {
        in.search->radiusSearch(x[static_cast<std::size_t>(c)], in.absorb_radius + 0.5 * longest, idx, d2);
        for (const int a : idx)
          if (state[static_cast<std::size_t>(a)] == Free && (*in.candidate)[static_cast<std::size_t>(a)] &&
              distanceToPolyline(x[static_cast<std::size_t>(a)], x, chain) <= in.absorb_radius) {
            state[static_cast<std::size_t>(a)] = Used;
            absorbed.push_back(a);
          }
      }
    std::sort(absorbed.begin(), absorbed.end());
    result.branches.push_back(std::move(chain));
    result.absorbed.push_back(std::move(absorbed));
  }
  std::sort(result.rejected.begin(), result.rejected.end());
  return result;
}

} // namespace l1skeleton
} // namespace pcl
