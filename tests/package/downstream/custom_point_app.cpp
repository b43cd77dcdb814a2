/*
 * pcl_l1skeleton downstream check: pcl::L1MedialSkeleton compiled in the user's program
 * for a point type of its own, which the library cannot have precompiled.
 */
#define PCL_L1SKELETON_NO_PRECOMPILE
#include <pcl_l1skeleton/l1_medial_skeleton.h>

#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include "cylinder.h"

#include <cstdio>

namespace downstream
{
/** \brief A scanner point with a per-point quality, as user code defines them. */
struct EIGEN_ALIGN16 ScanPoint
{
  PCL_ADD_POINT4D;
  float quality;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};
} // namespace downstream

POINT_CLOUD_REGISTER_POINT_STRUCT(downstream::ScanPoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, quality, quality))

int
main()
{
  pcl::PointCloud<downstream::ScanPoint>::Ptr cloud(new pcl::PointCloud<downstream::ScanPoint>);
  makeCylinder(*cloud);
  for (auto& p : *cloud)
    p.quality = 1.f;

  pcl::L1MedialSkeleton<downstream::ScanPoint> skel;
  skel.setInputCloud(cloud);
  skel.setSeed(7);
  if (skel.getSeed() != 7) {
    std::fprintf(stderr, "getSeed() does not return what setSeed() was given\n");
    return 1;
  }
  pcl::CurveSkeleton skeleton;
  if (!skel.compute(skeleton)) {
    std::fprintf(stderr, "compute() failed on a cylinder of %zu custom points\n", cloud->size());
    return 1;
  }
  if (!checkCylinderSkeleton(skeleton, cloud->size()))
    return 1;
  std::printf("custom_point_app: ok, %zu nodes\n", skeleton.nodes.size());
  return 0;
}
