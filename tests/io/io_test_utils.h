/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * Helpers shared by the I/O tests.
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace io_test
{
/** A fresh, empty folder for one test, under the build's test folder. */
inline std::string
freshFolder(const std::string& name)
{
  const std::filesystem::path folder =
      std::filesystem::path(PCL_L1SKELETON_TEST_TMP_DIR) / ("io_" + name);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

/** Uniform in [-1, 1) from the raw 64-bit output, identical on every standard library. */
inline double
uniform(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * 0x1.0p-52 - 1.0;
}

/** Points with varied magnitudes: georeferenced offsets, unit-sized and tiny values, so
 *  that a writer losing digits is caught. */
inline pcl::PointCloud<pcl::PointXYZ>
randomCloud(std::size_t size, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const double scales[] = {1.0, 1e-6, 3.7e5, 1e-30, 12345.678};
  for (std::size_t i = 0; i < size; ++i) {
    const double scale = scales[i % 5];
    cloud.push_back(pcl::PointXYZ(static_cast<float>(scale * uniform(rng)),
                                  static_cast<float>(scale * uniform(rng)),
                                  static_cast<float>((i % 2 == 0 ? 4.0e6 : 0.0) + scale * uniform(rng))));
  }
  return cloud;
}

/** Same floats, NaN equal to NaN. */
inline bool
sameFloat(float a, float b)
{
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

inline void
expectSamePoints(const pcl::PointCloud<pcl::PointXYZ>& expected,
                 const pcl::PointCloud<pcl::PointXYZ>& actual)
{
  ASSERT_EQ(expected.size(), actual.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_TRUE(sameFloat(expected[i].x, actual[i].x)) << "point " << i;
    EXPECT_TRUE(sameFloat(expected[i].y, actual[i].y)) << "point " << i;
    EXPECT_TRUE(sameFloat(expected[i].z, actual[i].z)) << "point " << i;
  }
}

inline void
writeBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(static_cast<bool>(out)) << path;
}

inline std::string
readBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/** Entries of a folder whose name contains ".tmp." (left-over temporary files). */
inline std::vector<std::string>
temporaryFilesIn(const std::string& folder)
{
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp.") != std::string::npos)
      found.push_back(name);
  }
  return found;
}

} // namespace io_test
