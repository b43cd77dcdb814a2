/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

// Shared pieces of the unit tests: reproducible random numbers, the obvious brute-force
// neighbour search that the fast ones are compared against, and small point-set makers.

#include <pcl_l1skeleton/common/neighbor_search.h>
#include <pcl_l1skeleton/common/point_types.h>
#include <pcl_l1skeleton/graph/graph_cleanup.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace unit
{
using pcl::l1skeleton::NeighborSearch;
using pcl::l1skeleton::Points;

constexpr double kPi = 3.14159265358979323846;

/** \brief Reproducible uniform and normal numbers from the raw 64-bit Mersenne Twister
 *  output (the standard fixes that sequence, not the distributions'). */
class Random
{
public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /** \brief Uniform in (0, 1]. */
  double
  uniform()
  {
    return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
  }

  /** \brief Uniform in (lo, hi]. */
  double
  uniform(double lo, double hi)
  {
    return lo + (hi - lo) * uniform();
  }

  /** \brief Standard normal (Box-Muller). */
  double
  normal()
  {
    const double radius = std::sqrt(-2.0 * std::log(uniform()));
    return radius * std::cos(2.0 * kPi * uniform());
  }

  /** \brief A point uniform in the box [lo, hi]^3. */
  Eigen::Vector3d
  inBox(double lo, double hi)
  {
    const double x = uniform(lo, hi), y = uniform(lo, hi), z = uniform(lo, hi);
    return {x, y, z};
  }

  /** \brief A unit vector uniform on the sphere. */
  Eigen::Vector3d
  onSphere()
  {
    const double x = normal(), y = normal(), z = normal();
    Eigen::Vector3d v(x, y, z);
    return v.normalized();
  }

  /** \brief An integer in [0, n). */
  std::size_t
  index(std::size_t n)
  {
    return static_cast<std::size_t>(engine_() % n);
  }

private:
  std::mt19937_64 engine_;
};

/** \brief n points uniform in the box [lo, hi]^3. */
inline Points
boxCloud(std::size_t n, double lo, double hi, std::uint64_t seed)
{
  Random rng(seed);
  Points p;
  p.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    p.push_back(rng.inBox(lo, hi));
  return p;
}

/** \brief The obvious search: test every point. Finite points only; kNN sorted by
 *  (distance, index). */
class BruteForceSearch : public NeighborSearch
{
public:
  explicit BruteForceSearch(const Points& points) : points_(points) {}

  void
  radiusSearch(const Eigen::Vector3d& query,
               double radius,
               std::vector<int>& indices,
               std::vector<double>& sqr_distances) const override
  {
    indices.clear();
    sqr_distances.clear();
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double d2 = (points_[i] - query).squaredNorm();
      if (points_[i].allFinite() && d2 <= radius * radius) {
        indices.push_back(static_cast<int>(i));
        sqr_distances.push_back(d2);
      }
    }
  }

  void
  nearestKSearch(const Eigen::Vector3d& query,
                 int k,
                 std::vector<int>& indices,
                 std::vector<double>& sqr_distances) const override
  {
    nearestK(query, k, -1, indices, sqr_distances);
  }

  /** \brief kNN excluding the point skip (when >= 0). */
  void
  nearestK(const Eigen::Vector3d& query,
           int k,
           int skip,
           std::vector<int>& indices,
           std::vector<double>& sqr_distances) const
  {
    std::vector<std::pair<double, int>> all;
    for (std::size_t i = 0; i < points_.size(); ++i)
      if (points_[i].allFinite() && static_cast<int>(i) != skip)
        all.emplace_back((points_[i] - query).squaredNorm(), static_cast<int>(i));
    std::sort(all.begin(), all.end());
    all.resize(std::min(all.size(), static_cast<std::size_t>(std::max(k, 0))));
    indices.clear();
    sqr_distances.clear();
    for (const auto& a : all) {
      indices.push_back(a.second);
      sqr_distances.push_back(a.first);
    }
  }

  std::size_t
  size() const override
  {
    return points_.size();
  }

private:
  const Points& points_;
};

/** \brief The (index, squared distance) pairs of a query, sorted by index, so that two
 *  searches returning the same set in different orders compare equal. */
inline std::vector<std::pair<int, double>>
asSortedSet(const std::vector<int>& indices, const std::vector<double>& sqr_distances)
{
  std::vector<std::pair<int, double>> out;
  for (std::size_t k = 0; k < indices.size(); ++k)
    out.emplace_back(indices[k], sqr_distances[k]);
  std::sort(out.begin(), out.end());
  return out;
}

/** \brief Append a chain of `count` nodes evenly from a to b (both included) to the graph,
 *  with an edge between consecutive nodes.
 * \return the index of its first node (at a) */
inline int
addChain(pcl::l1skeleton::Graph& g, const Eigen::Vector3d& a, const Eigen::Vector3d& b, int count)
{
  const int first = static_cast<int>(g.nodes.size());
  for (int i = 0; i < count; ++i)
    g.nodes.push_back(a + (b - a) * (static_cast<double>(i) / (count - 1)));
  for (int i = first + 1; i < first + count; ++i)
    g.edges.push_back({i - 1, i});
  return first;
}

/** \brief Append to g an arc of the circle of radius r about the origin in the xy plane:
 *  nodes at from_deg, from_deg + step_deg, ... up to to_deg degrees, with an edge between
 *  consecutive nodes.
 * \return the index of its first node (at from_deg) */
inline int
addArc(pcl::l1skeleton::Graph& g, double r, int from_deg, int to_deg, int step_deg)
{
  const int first = static_cast<int>(g.nodes.size());
  for (int d = from_deg; d <= to_deg; d += step_deg)
    g.nodes.emplace_back(r * std::cos(d * kPi / 180.0), r * std::sin(d * kPi / 180.0), 0.0);
  for (int i = first + 1; i < static_cast<int>(g.nodes.size()); ++i)
    g.edges.push_back({i - 1, i});
  return first;
}

/** \brief Append count points, uniform in (t, phi), on the side of the cylinder of the given
 *  radius around the segment a-b (no caps). */
inline void
addTubeSurface(Points& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int count, Random& rng)
{
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  for (int i = 0; i < count; ++i) {
    const double t = rng.uniform(), phi = 2.0 * kPi * rng.uniform();
    q.push_back(a + t * (b - a) + radius * (std::cos(phi) * u + std::sin(phi) * v));
  }
}

/** \brief The same local radius and formation h at every node of g. */
inline pcl::l1skeleton::NodeScales
uniformScales(const pcl::l1skeleton::Graph& g, double radius, double h)
{
  pcl::l1skeleton::NodeScales s;
  s.radius.assign(g.nodes.size(), radius);
  s.h.assign(g.nodes.size(), h);
  return s;
}

/** \brief Whether the graph has an edge between a and b, in either direction. */
inline bool
hasEdge(const pcl::l1skeleton::Graph& g, int a, int b)
{
  for (const pcl::l1skeleton::Edge& e : g.edges)
    if ((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a))
      return true;
  return false;
}

} // namespace unit
