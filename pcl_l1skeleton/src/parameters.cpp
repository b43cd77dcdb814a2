/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/parameters.h>

#include <cmath>
#include <sstream>

namespace pcl
{
namespace l1skeleton
{
namespace
{
bool
finite(double v)
{
  return std::isfinite(v);
}
} // namespace

std::string
Parameters::validate() const
{
  std::ostringstream msg;
  if (!finite(mu) || mu < 0.0 || mu >= 0.5)
    msg << "mu must be in [0, 0.5) (Eq. 3 needs 0 <= mu sigma < 1/2), got " << mu;
  else if (!finite(initial_radius) || initial_radius < 0.0)
    msg << "initial radius h0 must be positive, or 0 for automatic, got " << initial_radius;
  else if (!finite(initial_radius_factor) || initial_radius_factor <= 0.0)
    msg << "initial radius factor must be positive, got " << initial_radius_factor;
  else if (!finite(growth_ratio) || growth_ratio <= 0.0)
    msg << "radius growth ratio (dh / h0) must be positive, got " << growth_ratio;
  else if (!finite(min_relative_growth) || min_relative_growth < 0.0)
    msg << "minimum relative radius growth must be 0 or more, got " << min_relative_growth;
  else if (!finite(density_radius_ratio) || density_radius_ratio <= 0.0)
    msg << "density radius ratio (h_d / h0) must be positive, got " << density_radius_ratio;
  else if (sigma_smoothing_k < 1)
    msg << "sigma smoothing K must be at least 1, got " << sigma_smoothing_k;
  else if (!finite(branch_threshold) || branch_threshold <= 1.0 / 3.0 || branch_threshold >= 1.0)
    msg << "branch threshold must be in (1/3, 1) (sigma lies in [1/3, 1]), got "
        << branch_threshold;
  else if (!finite(tracing_cosine) || tracing_cosine < -1.0 || tracing_cosine >= 0.0)
    msg << "tracing cosine must be in [-1, 0), got " << tracing_cosine;
  else if (min_branch_size < 2)
    msg << "minimum branch size must be at least 2, got " << min_branch_size;
  else if (sample_count < 0)
    msg << "sample count must be positive, or 0 to use the sample ratio, got " << sample_count;
  else if (!finite(sample_ratio) || sample_ratio <= 0.0 || sample_ratio > 1.0)
    msg << "sample ratio must be in (0, 1], got " << sample_ratio;
  else if (min_sample_count < 1)
    msg << "minimum sample count must be at least 1, got " << min_sample_count;
  else if (max_iterations_per_stage < 1)
    msg << "iterations per stage must be at least 1, got " << max_iterations_per_stage;
  else if (!finite(convergence_tolerance) || convergence_tolerance < 0.0)
    msg << "convergence tolerance must be non-negative, got " << convergence_tolerance;
  else if (!finite(relaxation) || relaxation < 1.0 || relaxation >= 2.0)
    msg << "relaxation must be in [1, 2), got " << relaxation;
  else if (max_stages < 1)
    msg << "maximum number of stages must be at least 1, got " << max_stages;
  else if (threads < 0)
    msg << "thread count must be non-negative (0: all cores), got " << threads;
  return msg.str();
}

} // namespace l1skeleton
} // namespace pcl
