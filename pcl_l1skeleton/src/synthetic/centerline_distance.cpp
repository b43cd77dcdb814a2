/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/centerline_distance.h>

#include "segment_geometry.h"

#include <algorithm>
#include <limits>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace
{
/** \brief Radius of node i, 0 when the radius vector is too short (not a valid centerline,
 *  but the queries must not read out of bounds). */
double
radiusOf(const Centerline& centerline, int i)
{
  return static_cast<std::size_t>(i) < centerline.radius.size() ? centerline.radius[i] : 0.0;
}

bool
validEdge(const Edge& e, std::size_t num_nodes)
{
  return e[0] >= 0 && e[1] >= 0 && static_cast<std::size_t>(e[0]) < num_nodes &&
         static_cast<std::size_t>(e[1]) < num_nodes;
}
} // namespace

double
distanceToCenterline(const Centerline& centerline, const Eigen::Vector3d& p, double* local_radius)
{
  double best = std::numeric_limits<double>::infinity();
  double best_radius = 0.0;
  for (const Edge& e : centerline.edges) {
    if (!validEdge(e, centerline.nodes.size()))
      continue;
    double radius;
    const double d = detail::distanceToTubeAxis(centerline.nodes[e[0]],
                                                centerline.nodes[e[1]],
                                                radiusOf(centerline, e[0]),
                                                radiusOf(centerline, e[1]),
                                                p,
                                                radius);
    if (d < best) {
      best = d;
      best_radius = radius;
    }
  }
  if (local_radius)
    *local_radius = best_radius;
  return best;
}

double
tubeClearance(const Centerline& centerline, const Eigen::Vector3d& p)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Edge& e : centerline.edges) {
    if (!validEdge(e, centerline.nodes.size()))
      continue;
    const double c = detail::tubeClearance(centerline.nodes[e[0]],
                                           centerline.nodes[e[1]],
                                           radiusOf(centerline, e[0]),
                                           radiusOf(centerline, e[1]),
                                           p);
    best = std::min(best, c);
  }
  return best;
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
