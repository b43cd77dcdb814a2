/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/contraction/contraction_step.h>
#include <pcl_l1skeleton/contraction/kernel.h>

namespace pcl
{
namespace l1skeleton
{
Eigen::Vector3d
attractionTerm(const Eigen::Vector3d& x,
               const Points& points,
               const std::vector<double>& weights,
               const std::vector<int>& neighbors,
               const std::vector<double>& sqr_distances,
               double h,
               AttractionWeight weight_kind,
               double* total_weight)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (std::size_t k = 0; k < neighbors.size(); ++k) {
    const auto j = static_cast<std::size_t>(neighbors[k]);
    double alpha = theta(sqr_distances[k], h);
    if (weight_kind == AttractionWeight::L1Median)
      alpha /= guardedDistance(sqr_distances[k], h);
    if (!weights.empty())
      alpha *= weights[j];
    sum += alpha * points[j];
    total += alpha;
  }
  if (total_weight)
    *total_weight = total;
  if (!(total > 0.0))
    return x;
  return sum / total;
}

Eigen::Vector3d
repulsionTerm(const Eigen::Vector3d& x,
              const Points& samples,
              const std::vector<int>& neighbors,
              double h)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (const int i : neighbors) {
    const Eigen::Vector3d d = x - samples[static_cast<std::size_t>(i)];
    const double r2 = d.squaredNorm();
    const double r = guardedDistance(r2, h);
    const double beta = theta(r2, h) / (r * r);
    sum += beta * d;
    total += beta;
  }
  if (!(total > 0.0))
    return Eigen::Vector3d::Zero();
  return sum / total;
}

Eigen::Vector3d
contractionStep(const Eigen::Vector3d& x,
                const Points& points,
                const std::vector<double>& weights,
                const std::vector<int>& input_neighbors,
                const std::vector<double>& input_sqr_distances,
                const Points& samples,
                const std::vector<int>& sample_neighbors,
                double sigma,
                double mu,
                double h,
                AttractionWeight weight_kind)
{
  double total = 0.0;
  const Eigen::Vector3d attraction = attractionTerm(
      x, points, weights, input_neighbors, input_sqr_distances, h, weight_kind, &total);
  if (!(total > 0.0))
    return x; // nothing to contract onto: the sample waits for a larger h
  return attraction + mu * sigma * repulsionTerm(x, samples, sample_neighbors, h);
}

} // namespace l1skeleton
} // namespace pcl
