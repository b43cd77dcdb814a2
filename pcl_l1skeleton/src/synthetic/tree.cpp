/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/random.h>
#include <pcl_l1skeleton/synthetic/shapes.h>

#include "centerline_builder.h"
#include "random_streams.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

/** \brief How the branches of one level grow. */
struct Level
{
  double min_length, max_length; //!< length of a branch
  int segments;                   //!< segments of its polyline
  double r_start, r_end;          //!< radius at its first own node and at its tip
  double min_angle, max_angle;    //!< angle from the parent's direction at the joint (degrees)
  double bend;                    //!< random change of direction per segment
  double rise;                    //!< upward pull per segment
  int min_children, max_children; //!< branches of the next level that it carries
  int first_child_node;           //!< lowest node index that may carry a child
};

// Trunk, branches, sub-branches, twigs. The steps between levels keep every cone well under
// 45 degrees even where a branch leaves its thicker parent. Branches leave at 40 degrees or
// more, so that two straight ones are 4 sin(20 deg) = 1.37 times their summed radii apart
// where the clearance rule starts, enough for the margin.
constexpr Level kLevels[] = {
  {1.0, 1.0, 8, 0.08, 0.06, 0.0, 0.0, 0.05, 0.0, 4, 4, 3},
  {0.45, 0.6, 5, 0.05, 0.042, 40.0, 60.0, 0.15, 0.1, 2, 3, 2},
  {0.22, 0.3, 3, 0.038, 0.034, 40.0, 55.0, 0.15, 0.1, 1, 2, 1},
  {0.12, 0.16, 2, 0.03, 0.03, 40.0, 55.0, 0.1, 0.05, 0, 0, 1},
};
constexpr int kNumLevels = sizeof(kLevels) / sizeof(kLevels[0]);
// Outside the joint zone two tubes must stay this much further apart than their radii.
constexpr double kMargin = 0.02;
// Points closer than this many times their summed radii along the tree are parts of one
// joint and may touch. The shapes' tests use 4.5: this checks every pair they check.
constexpr double kJointZone = 4.0;
// Step between the points of the centerlines compared by the clearance rule.
constexpr double kStep = 0.01;
constexpr int kAttempts = 20;

/** \brief Shortest distances along the edges from source to every node (Dijkstra). */
std::vector<double>
geodesicDistances(const Centerline& centerline, int source)
{
  const std::size_t n = centerline.nodes.size();
  std::vector<std::vector<std::pair<int, double>>> adjacency(n);
  for (const Edge& e : centerline.edges) {
    const double w = (centerline.nodes[e[0]] - centerline.nodes[e[1]]).norm();
    adjacency[e[0]].emplace_back(e[1], w);
    adjacency[e[1]].emplace_back(e[0], w);
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[source] = 0.0;
  queue.emplace(0.0, source);
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i])
      continue;
    for (const auto& [j, w] : adjacency[i]) {
      if (d + w < dist[j]) {
        dist[j] = d + w;
        queue.emplace(dist[j], j);
      }
    }
  }
  return dist;
}

/** \brief Two unit vectors normal to the unit vector t and to each other. */
std::pair<Eigen::Vector3d, Eigen::Vector3d>
normalBasis(const Eigen::Vector3d& t)
{
  const Eigen::Vector3d helper =
      std::abs(t.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = t.cross(helper).normalized();
  return {e1, t.cross(e1)};
}

/** \brief A branch being drawn: its polyline from the joint (node 0) and its radii. */
struct Candidate
{
  Points points;
  std::vector<double> radius;
};

class TreeGrower
{
public:
  explicit TreeGrower(std::uint64_t seed) : rng_(deriveSeed(seed, detail::kTreeStream)) {}

  Centerline
  grow()
  {
    // The trunk grows from the ground up the z axis, as the base of every level.
    Candidate trunk = drawPolyline({0.0, 0.0, -0.5}, Eigen::Vector3d::UnitZ(), 0.08, kLevels[0]);
    std::vector<int> nodes{builder_.node(trunk.points[0], trunk.radius[0])};
    for (std::size_t k = 1; k < trunk.points.size(); ++k)
      nodes.push_back(builder_.extend(nodes.back(), trunk.points[k], trunk.radius[k]));
    growChildren(nodes, 0);
    return builder_.take();
  }

private:
  /** \brief A polyline of the level from start along direction, bending at random. */
  Candidate
  drawPolyline(const Eigen::Vector3d& start,
               Eigen::Vector3d direction,
               double start_radius,
               const Level& level)
  {
    Candidate c;
    const double length = rng_.uniform(level.min_length, level.max_length);
    const double step = length / level.segments;
    c.points.push_back(start);
    c.radius.push_back(start_radius);
    for (int k = 1; k <= level.segments; ++k) {
      c.points.push_back(c.points.back() + step * direction);
      const double f = level.segments > 1 ? (k - 1.0) / (level.segments - 1.0) : 0.0;
      c.radius.push_back(level.r_start + f * (level.r_end - level.r_start));
      direction = (direction + level.bend * rng_.unitVector() +
                   level.rise * Eigen::Vector3d::UnitZ())
                      .normalized();
    }
    return c;
  }

  /** \brief Whether the candidate keeps clear of every tube of the tree away from its joint:
   *  two points of the centerlines that are kJointZone times their summed radii apart along
   *  the tree must be more than their summed radii plus kMargin apart in space. Checked on
   *  points every kStep along both centerlines. */
  bool
  fits(const Candidate& c, int joint) const
  {
    struct AxisPoint
    {
      Eigen::Vector3d p;
      double r;
      double along; //!< distance along the tree to the joint
    };
    const Centerline& tree = builder_.current();
    const std::vector<double> geodesic = geodesicDistances(tree, joint);
    std::vector<AxisPoint> existing;
    for (const Edge& e : tree.edges) {
      const Eigen::Vector3d &a = tree.nodes[e[0]], &b = tree.nodes[e[1]];
      const double length = (b - a).norm();
      const int steps = static_cast<int>(std::ceil(length / kStep));
      for (int j = 0; j <= steps; ++j) {
        const double t = static_cast<double>(j) / steps;
        existing.push_back({a + t * (b - a),
                            tree.radius[e[0]] + t * (tree.radius[e[1]] - tree.radius[e[0]]),
                            std::min(geodesic[e[0]] + t * length, geodesic[e[1]] + (1.0 - t) * length)});
      }
    }
    double arc = 0.0;
    for (std::size_t k = 0; k + 1 < c.points.size(); ++k) {
      const Eigen::Vector3d &a = c.points[k], &b = c.points[k + 1];
      const double length = (b - a).norm();
      const int steps = static_cast<int>(std::ceil(length / kStep));
      for (int j = 0; j <= steps; ++j) {
        const double t = static_cast<double>(j) / steps;
        const Eigen::Vector3d q = a + t * (b - a);
        const double r = c.radius[k] + t * (c.radius[k + 1] - c.radius[k]);
        const double along = arc + t * length;
        for (const AxisPoint& x : existing) {
          const double radii = r + x.r;
          if (along + x.along >= kJointZone * radii && (q - x.p).norm() < radii + kMargin)
            return false;
        }
      }
      arc += length;
    }
    return true;
  }

  /** \brief Grow the branches of the next level on the branch made of nodes. */
  void
  growChildren(const std::vector<int>& nodes, int level)
  {
    if (level + 1 >= kNumLevels)
      return;
    const Level& spec = kLevels[level];
    const Level& child_spec = kLevels[level + 1];
    // Distinct carrier nodes among the interior ones, by a partial Fisher-Yates shuffle.
    std::vector<int> slots;
    for (int k = spec.first_child_node; k + 1 < static_cast<int>(nodes.size()); ++k)
      slots.push_back(k);
    const int wanted =
        spec.min_children +
        static_cast<int>(rng_.index(static_cast<std::size_t>(spec.max_children - spec.min_children + 1)));
    const int count = std::min(wanted, static_cast<int>(slots.size()));
    for (int i = 0; i < count; ++i)
      std::swap(slots[i], slots[i + rng_.index(slots.size() - i)]);
    std::sort(slots.begin(), slots.begin() + count);
    const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
    const double start_azimuth = rng_.uniform(0.0, 2.0 * kPi);
    for (int i = 0; i < count; ++i) {
      const int joint = nodes[slots[i]];
      const Centerline& tree = builder_.current();
      const Eigen::Vector3d axis =
          (tree.nodes[nodes[slots[i] + 1]] - tree.nodes[joint]).normalized();
      const auto [e1, e2] = normalBasis(axis);
      for (int attempt = 0; attempt < kAttempts; ++attempt) {
        // Successive children turn by the golden angle so that they spread around the parent.
        const double azimuth =
            start_azimuth + golden_angle * i + rng_.uniform(-0.35, 0.35) + attempt * 2.0;
        const double angle = rng_.uniform(child_spec.min_angle, child_spec.max_angle) * kPi / 180.0;
        const Eigen::Vector3d direction =
            std::cos(angle) * axis +
            std::sin(angle) * (std::cos(azimuth) * e1 + std::sin(azimuth) * e2);
        const Candidate c =
            drawPolyline(tree.nodes[joint], direction, tree.radius[joint], child_spec);
        if (!fits(c, joint))
          continue;
        std::vector<int> child{joint};
        for (std::size_t k = 1; k < c.points.size(); ++k)
          child.push_back(builder_.extend(child.back(), c.points[k], c.radius[k]));
        growChildren(child, level + 1);
        break;
      }
    }
  }

  Random rng_;
  detail::CenterlineBuilder builder_;
};
} // namespace

Centerline
makeTree(std::uint64_t seed)
{
  return TreeGrower(seed).grow();
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
