/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/branches/branch_growth.h>
#include <pcl_l1skeleton/common/uniform_grid.h>

#include <algorithm>
#include <limits>
#include <numeric>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// Outward direction at a branch end, from a sample a few steps inside the chain so that
// one noisy last step does not decide it.
Eigen::Vector3d
endDirection(const SampleState& s, const std::vector<int>& chain, bool front)
{
  const std::size_t n = chain.size();
  const std::size_t back = std::min<std::size_t>(2, n - 1);
  const int end = front ? chain.front() : chain.back();
  const int inner = front ? chain[back] : chain[n - 1 - back];
  const Eigen::Vector3d d = s.x[static_cast<std::size_t>(end)] - s.x[static_cast<std::size_t>(inner)];
  const double len = d.norm();
  return len > 0.0 ? Eigen::Vector3d(d / len) : Eigen::Vector3d::Zero();
}

int
find(std::vector<int>& parent, int a)
{
  while (parent[static_cast<std::size_t>(a)] != a) {
    parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    a = parent[static_cast<std::size_t>(a)];
  }
  return a;
}
} // namespace

int
selectBridgePoints(SampleState& s, double h)
{
  UniformGrid grid;
  grid.build(s.positionsWhere([&](std::size_t i) { return s.isMoving(i); }), h);
  std::vector<int> idx;
  std::vector<double> d2;
  int made = 0;
  for (const auto& chain : s.branches) {
    if (chain.size() < 2)
      continue;
    for (const bool front : {true, false}) {
      const int end = front ? chain.front() : chain.back();
      // An end linked to anything beyond its own chain is connected already.
      if (s.links.degree(end) > 1)
        continue;
      const Eigen::Vector3d dir = endDirection(s, chain, front);
      if (dir.isZero())
        continue;
      const Eigen::Vector3d& e = s.x[static_cast<std::size_t>(end)];
      grid.radiusSearch(e, h, idx, d2);
      int best = -1;
      double best_d2 = std::numeric_limits<double>::max();
      for (std::size_t k = 0; k < idx.size(); ++k) {
        if ((s.x[static_cast<std::size_t>(idx[k])] - e).dot(dir) <= 0.0)
          continue; // behind the end: not along the branch
        if (d2[k] < best_d2 || (d2[k] == best_d2 && idx[k] < best)) {
          best = idx[k];
          best_d2 = d2[k];
        }
      }
      if (best < 0)
        continue;
      s.links.link(end, best);
      s.label[static_cast<std::size_t>(best)] = SampleLabel::Bridge;
      ++made;
    }
  }
  return made;
}

int
collapseBridgesIntoJoints(SampleState& s, double joint_radius, double h)
{
  std::vector<int> bridges;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.label[i] == SampleLabel::Bridge)
      bridges.push_back(static_cast<int>(i));
  if (bridges.empty())
    return 0;

  UniformGrid grid;
  grid.build(s.positionsWhere([&](std::size_t i) { return s.label[i] == SampleLabel::Bridge; }),
             joint_radius);
  std::vector<int> parent(s.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> idx;
  std::vector<double> d2;
  for (const int b : bridges) {
    grid.radiusSearch(s.x[static_cast<std::size_t>(b)], joint_radius, idx, d2);
    for (const int o : idx) {
      const int ra = find(parent, b), rb = find(parent, o);
      if (ra != rb)
        parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  }

  int joints = 0;
  for (const int b : bridges) {
    if (find(parent, b) != b)
      continue; // not the representative (the smallest index) of its cluster
    std::vector<int> cluster;
    for (const int o : bridges)
      if (find(parent, o) == b)
        cluster.push_back(o);
    if (cluster.size() < 2 && s.links.degree(b) < 2)
      continue; // a lone bridge of a single branch keeps contracting
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const int o : cluster)
      mean += s.x[static_cast<std::size_t>(o)];
    mean /= static_cast<double>(cluster.size());
    for (const int o : cluster)
      if (o != b) {
        s.links.absorb(o, b);
        s.label[static_cast<std::size_t>(o)] = SampleLabel::Removed;
      }
    s.x[static_cast<std::size_t>(b)] = mean;
    s.label[static_cast<std::size_t>(b)] = SampleLabel::Branch;
    s.frozen_h[static_cast<std::size_t>(b)] = h;
    ++joints;
  }
  return joints;
}

} // namespace l1skeleton
} // namespace pcl
