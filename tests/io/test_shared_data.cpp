/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * The real scans of the shared data folder, when it is present: every file is read with
 * the point count its source states.
 */
#include <pcl_l1skeleton/io/cloud_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

namespace fs = std::filesystem;

TEST(SharedData, EveryScanIsReadWithItsKnownPointCount)
{
  const fs::path folder(PCL_L1SKELETON_SHARED_DATA_DIR);
  if (!fs::is_directory(folder))
    GTEST_SKIP() << "no shared data folder at " << folder;
  // Counts from the data folder's README (the sources' own counts).
  const std::map<std::string, std::size_t> known = {
      {"y_noisy.ply", 7029},   {"mimosa.ply", 40551},   {"yoga3.ply", 21903},
      {"couple.ply", 43545},   {"corn.ply", 62890},     {"lamppost.pcd", 1771},
      {"lab_tree.pcd", 12595}};
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    const std::string extension = pcl::l1skeleton::io::extensionOf(name);
    if (extension != ".ply" && extension != ".pcd" && extension != ".xyz" &&
        extension != ".txt" && extension != ".csv")
      continue; // README and other documents
    SCOPED_TRACE(name);
    pcl::PointCloud<pcl::PointXYZ> cloud;
    std::string error;
    ASSERT_TRUE(pcl::l1skeleton::io::readPointCloud(entry.path().string(), cloud, error))
        << error;
    ++files;
    const auto count = known.find(name);
    if (count != known.end()) {
      EXPECT_EQ(cloud.size(), count->second);
    }
    for (const pcl::PointXYZ& p : cloud) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    }
  }
  for (const auto& [name, count] : known) {
    if (!fs::exists(folder / name))
      ADD_FAILURE() << name << " (" << count << " points) is missing from " << folder;
  }
  EXPECT_GE(files, known.size());
}
