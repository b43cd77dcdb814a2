/*
 * pcl_l1skeleton downstream check: the public types through the headers target alone.
 */
#include <pcl_l1skeleton/curve_skeleton.h>

#include <pcl/console/print.h>

#include <cstdio>

int
main()
{
  pcl::CurveSkeleton skeleton;
  if (!skeleton.empty()) {
    std::fprintf(stderr, "a new CurveSkeleton is not empty\n");
    return 1;
  }
  skeleton.nodes.push_back(pcl::PointXYZ(0.f, 0.f, 0.f));
  skeleton.nodes.push_back(pcl::PointXYZ(1.f, 0.f, 0.f));
  pcl::Vertices edge;
  edge.vertices = {0, 1};
  skeleton.edges.push_back(edge);
  skeleton.node_type = {pcl::SkeletonNodeType::End, pcl::SkeletonNodeType::End};
  skeleton.num_branches = 1;
  if (skeleton.empty() || skeleton.nodes.size() != 2) {
    std::fprintf(stderr, "CurveSkeleton does not hold its two nodes\n");
    return 1;
  }
  skeleton.clear();
  if (!skeleton.empty() || !skeleton.edges.empty() || skeleton.num_branches != 0) {
    std::fprintf(stderr, "CurveSkeleton::clear() leaves data behind\n");
    return 1;
  }
  // pcl::console lives in libpcl_common: this links only if the exported headers target
  // carries PCL common.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  if (pcl::console::getVerbosityLevel() != pcl::console::L_ERROR) {
    std::fprintf(stderr, "pcl::console did not keep the verbosity level\n");
    return 1;
  }
  std::printf("headers_app: ok\n");
  return 0;
}
