/*
 * pcl_l1skeleton downstream check: pcl::L1MedialSkeleton<pcl::PointXYZ> from the installed,
 * precompiled library.
 */
#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "cylinder.h"

#include <cstdio>

int
main()
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  makeCylinder(*cloud);

  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  skel.setInputCloud(cloud);
  skel.setMu(0.3);
  skel.setBranchThreshold(0.85);
  skel.setSeed(42);
  skel.setNumberOfThreads(1);
  // pcl::search::KdTree<pcl::PointXYZ> is compiled into libpcl_search: this links only if
  // the exported core target carries PCL search and kdtree.
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  skel.setSearchMethod(tree);
  if (skel.getMu() != 0.3 || skel.getBranchThreshold() != 0.85 || skel.getSeed() != 42 ||
      skel.getNumberOfThreads() != 1 || skel.getSearchMethod() != tree ||
      skel.getInputCloud() != cloud) {
    std::fprintf(stderr, "a getter does not return what its setter was given\n");
    return 1;
  }

  pcl::CurveSkeleton skeleton;
  if (!skel.compute(skeleton)) {
    std::fprintf(stderr, "compute() failed on a cylinder of %zu points\n", cloud->size());
    return 1;
  }
  if (!checkCylinderSkeleton(skeleton, cloud->size()))
    return 1;
  std::printf("skeleton_app: ok, %zu nodes, %zu edges\n", skeleton.nodes.size(),
              skeleton.edges.size());
  return 0;
}
