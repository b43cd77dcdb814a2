/*
 * pcl_l1skeleton downstream check: the I/O library, built without PCL io.
 */
#include <pcl_l1skeleton/io/cloud_io.h>

#include <cstdio>
#include <string>

int
main(int argc, char** argv)
{
  if (argc != 2) {
    std::fprintf(stderr, "usage: io_app <scratch folder>\n");
    return 2;
  }
  const std::string folder = argv[1];
  std::string error;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  if (pcl::l1skeleton::io::readPointCloud(folder + "/missing.pcd", cloud, error) ||
      error.empty()) {
    std::fprintf(stderr, "reading a missing file did not fail with a message\n");
    return 1;
  }
  for (int i = 0; i < 10; ++i)
    cloud.push_back(pcl::PointXYZ(static_cast<float>(i), 0.5f * i, -0.25f * i));
  const std::string path = folder + "/roundtrip.pcd";
  pcl::PointCloud<pcl::PointXYZ> back;
  if (!pcl::l1skeleton::io::writePointCloud(path, cloud, error) ||
      !pcl::l1skeleton::io::readPointCloud(path, back, error)) {
    std::fprintf(stderr, "PCD round trip failed: %s\n", error.c_str());
    return 1;
  }
  // Binary PCD stores the floats as they are, so the round trip is exact.
  if (back.size() != cloud.size()) {
    std::fprintf(stderr, "read %zu points back instead of %zu\n", back.size(), cloud.size());
    return 1;
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (back[i].x != cloud[i].x || back[i].y != cloud[i].y || back[i].z != cloud[i].z) {
      std::fprintf(stderr, "point %zu changed in the round trip\n", i);
      return 1;
    }
  }
  std::printf("io_app: ok\n");
  return 0;
}
