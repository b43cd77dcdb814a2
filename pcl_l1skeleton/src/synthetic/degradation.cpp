/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/degradation.h>

#include <cmath>
#include <sstream>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace
{
bool
inRange(double value, double lo, double hi)
{
  return std::isfinite(value) && value >= lo && value <= hi;
}
} // namespace

bool
checkDegradation(const Degradation& degradation, std::string& error)
{
  std::ostringstream msg;
  if (!(std::isfinite(degradation.noise) && degradation.noise >= 0.0))
    msg << "noise " << degradation.noise << " is not a non-negative finite fraction";
  else if (!inRange(degradation.outliers, 0.0, 1.0))
    msg << "outliers " << degradation.outliers << " is not a fraction in [0, 1]";
  else if (degradation.views < 0 || degradation.views > kMaxViews)
    msg << "views " << degradation.views << " is not in [0, " << kMaxViews << "]";
  else if (!inRange(degradation.nonuniform, 0.0, 1.0))
    msg << "nonuniform " << degradation.nonuniform << " is not a strength in [0, 1]";
  error = msg.str();
  return error.empty();
}

bool
degradationPreset(const std::string& name, Degradation& degradation)
{
  Degradation d;
  if (name == "clean") {
  }
  else if (name == "noise")
    d.noise = 0.005;
  else if (name == "outliers")
    d.outliers = 0.05;
  else if (name == "missing")
    d.views = 1;
  else if (name == "nonuniform")
    d.nonuniform = 1.0;
  else if (name == "all") {
    d.noise = 0.005;
    d.outliers = 0.05;
    d.views = 1;
    d.nonuniform = 1.0;
  }
  else
    return false;
  degradation = d;
  return true;
}

std::vector<std::string>
degradationPresetNames()
{
  return {"clean", "noise", "outliers", "missing", "nonuniform", "all"};
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
