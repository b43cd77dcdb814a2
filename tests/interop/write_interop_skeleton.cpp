/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * write_interop_skeleton OUT_DIR: computes the skeleton of a synthetic Y with the library,
 * writes it with writeSkeleton as y_skeleton.ply and y_skeleton.obj, and writes what is in
 * memory as y_skeleton.json (nodes as float values printed to round-trip, edges as 0-based
 * pairs), for read_skeleton_files.py to compare with what other tools read from the files.
 */
#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/io/skeleton_io.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>
#include <pcl_l1skeleton/synthetic/degradation.h>
#include <pcl_l1skeleton/synthetic/scan.h>
#include <pcl_l1skeleton/synthetic/shapes.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

namespace synthetic = pcl::l1skeleton::synthetic;

int
main(int argc, char** argv)
{
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];

  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Eigen::Vector3d& p :
       synthetic::makeScan(synthetic::makeY(), 3000, synthetic::Degradation{}, 5))
    cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::L1MedialSkeleton<pcl::PointXYZ> skeletonizer;
  skeletonizer.setInputCloud(cloud);
  pcl::CurveSkeleton skeleton;
  if (!skeletonizer.compute(skeleton) || skeleton.edges.empty()) {
    std::fprintf(stderr, "error: no skeleton with edges for the synthetic Y\n");
    return 1;
  }

  for (const char* extension : {".ply", ".obj"}) {
    std::string error;
    if (!pcl::l1skeleton::io::writeSkeleton(dir + "/y_skeleton" + extension, skeleton, error)) {
      std::fprintf(stderr, "error: %s\n", error.c_str());
      return 1;
    }
  }

  const std::string json_path = dir + "/y_skeleton.json";
  std::ofstream json(json_path);
  // max_digits10 digits: the decimal text reads back as the same float.
  json.precision(std::numeric_limits<float>::max_digits10);
  json << "{\n  \"nodes\": [";
  for (std::size_t i = 0; i < skeleton.nodes.size(); ++i) {
    const pcl::PointXYZ& p = skeleton.nodes[i];
    json << (i ? ", " : "") << "[" << p.x << ", " << p.y << ", " << p.z << "]";
  }
  json << "],\n  \"edges\": [";
  for (std::size_t e = 0; e < skeleton.edges.size(); ++e)
    json << (e ? ", " : "") << "[" << skeleton.edges[e].vertices[0] << ", "
         << skeleton.edges[e].vertices[1] << "]";
  json << "]\n}\n";
  json.close();
  if (!json) {
    std::fprintf(stderr, "error: cannot write %s\n", json_path.c_str());
    return 1;
  }
  std::printf("wrote the skeleton of a Y (%zu nodes, %zu edges) to %s/y_skeleton.{ply,obj,json}\n",
              skeleton.nodes.size(), skeleton.edges.size(), dir.c_str());
  return 0;
}
