/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * pcl_pipeline_example: pcl_l1skeleton as one step of an ordinary PCL pipeline.
 *
 *   pcl_pipeline_example INPUT.pcd OUTPUT.{ply,obj,pcd} [LEAF_SIZE]
 *
 * Loads a PCD with pcl::io::loadPCDFile, thins it with pcl::VoxelGrid (LEAF_SIZE in the
 * cloud's units; 0 skips the filter; default 1% of the bounding-box diagonal), skeletonizes it
 * with pcl::L1MedialSkeleton, writes the skeleton graph and prints a summary, one
 * "name value" pair a line.
 */
#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/io/skeleton_io.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>

#include <pcl/common/common.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

int
main(int argc, char** argv)
{
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s INPUT.pcd OUTPUT.{ply,obj,pcd} [LEAF_SIZE]\n", argv[0]);
    return 2;
  }
  const std::string input = argv[1];
  const std::string output = argv[2];

  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  if (pcl::io::loadPCDFile<pcl::PointXYZ>(input, *cloud) != 0 || cloud->empty()) {
    std::fprintf(stderr, "error: cannot read a non-empty point cloud from %s\n", input.c_str());
    return 1;
  }

  // Leaf size: the third argument, else 1% of the diagonal, which keeps the tubes of a scan
  // well sampled while bounding the number of points the skeleton has to contract.
  double leaf = 0.0;
  if (argc == 4) {
    char* end = nullptr;
    errno = 0;
    leaf = std::strtod(argv[3], &end);
    if (end == argv[3] || *end != '\0' || errno != 0 || !std::isfinite(leaf) || leaf < 0.0) {
      std::fprintf(stderr, "error: LEAF_SIZE must be a non-negative number, got '%s'\n",
                   argv[3]);
      return 2;
    }
  }
  else {
    pcl::PointXYZ lo, hi;
    pcl::getMinMax3D(*cloud, lo, hi);
    leaf = 0.01 * (hi.getVector3fMap() - lo.getVector3fMap()).norm();
  }

  pcl::PointCloud<pcl::PointXYZ>::Ptr filtered = cloud;
  if (leaf > 0.0) {
    filtered.reset(new pcl::PointCloud<pcl::PointXYZ>);
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(float(leaf), float(leaf), float(leaf));
    grid.filter(*filtered);
  }

  pcl::L1MedialSkeleton<pcl::PointXYZ> skeletonizer;
  skeletonizer.setInputCloud(filtered);
  skeletonizer.setSeed(0); // the same input gives the same skeleton
  pcl::CurveSkeleton skeleton;
  if (!skeletonizer.compute(skeleton)) {
    std::fprintf(stderr, "error: no skeleton for %s (see the message above)\n", input.c_str());
    return 1;
  }

  std::string error;
  if (!pcl::l1skeleton::io::writeSkeleton(output, skeleton, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }

  int junctions = 0, ends = 0;
  for (const pcl::SkeletonNodeType type : skeleton.node_type) {
    junctions += type == pcl::SkeletonNodeType::Junction;
    ends += type == pcl::SkeletonNodeType::End;
  }
  std::printf("input_points %zu\n", cloud->size());
  std::printf("filtered_points %zu\n", filtered->size());
  std::printf("leaf_size %g\n", leaf);
  std::printf("nodes %zu\n", skeleton.nodes.size());
  std::printf("edges %zu\n", skeleton.edges.size());
  std::printf("branches %d\n", skeleton.num_branches);
  std::printf("junctions %d\n", junctions);
  std::printf("ends %d\n", ends);
  std::printf("written %s\n", output.c_str());
  return 0;
}
