/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * The PCD reader: PCL's encodings, non-float coordinates, and corrupt headers that must
 * be refused before any data is decoded (test_pcd_against_pcl compares it with PCL's).
 */
#include "io/io_test_utils.h"

#include <pcl_l1skeleton/io/cloud_io.h>

#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <cstring>

using pcl::l1skeleton::io::readPointCloud;
using pcl::l1skeleton::io::readPointCloudFromBuffer;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

namespace
{
std::string
header(const std::string& fields,
       const std::string& sizes,
       const std::string& types,
       const std::string& counts,
       std::size_t points,
       const std::string& data)
{
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields +
         "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " + counts + "\nWIDTH " +
         std::to_string(points) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(points) + "\nDATA " + data + "\n";
}

template <typename T>
void
append(std::string& bytes, T value)
{
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T)); // PCD binary data is in the host's byte order
  bytes.append(raw, sizeof(T));
}

} // namespace

TEST(PcdReader, AsciiBinaryAndCompressedFromPcl)
{
  const std::string folder = io_test::freshFolder("pcd_encodings");
  const Cloud cloud = io_test::randomCloud(300, 21);
  pcl::PCDWriter writer;
  ASSERT_EQ(writer.writeASCII(folder + "/a.pcd", cloud, 9), 0); // 9 digits: exact floats
  ASSERT_EQ(writer.writeBinary(folder + "/b.pcd", cloud), 0);
  ASSERT_EQ(writer.writeBinaryCompressed(folder + "/c.pcd", cloud), 0);
  for (const char* name : {"a.pcd", "b.pcd", "c.pcd"}) {
    Cloud back;
    std::string error;
    ASSERT_TRUE(readPointCloud(folder + "/" + name, back, error)) << error;
    SCOPED_TRACE(name);
    io_test::expectSamePoints(cloud, back);
  }
}

TEST(PcdReader, RgbAndPaddingFieldsAreSkipped)
{
  // The layout of lab_tree.pcd: rgb, padding, x y z, padding.
  std::string bytes = header("rgb _ x y z _", "4 1 4 4 4 1", "F U F F F U", "1 12 1 1 1 4", 2,
                             "binary");
  for (int i = 0; i < 2; ++i) {
    append(bytes, 1.0f);
    bytes.append(12, '\x7f');
    append(bytes, 1.5f + static_cast<float>(i));
    append(bytes, -2.0f);
    append(bytes, 3.25f * static_cast<float>(i));
    bytes.append(4, '\x11');
  }
  Cloud cloud;
  std::string error;
  ASSERT_TRUE(readPointCloudFromBuffer(bytes, ".pcd", cloud, error)) << error;
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud[1].x, 2.5f);
  EXPECT_EQ(cloud[1].y, -2.0f);
  EXPECT_EQ(cloud[1].z, 3.25f);
}

TEST(PcdReader, DoubleAndIntegerCoordinatesAreConverted)
{
  std::string doubles = header("x y z", "8 8 8", "F F F", "1 1 1", 2, "binary");
  for (const double v : {1.5, -2.0, 4e6, 0.1, 0.2, 0.3})
    append(doubles, v);
  Cloud cloud;
  std::string error;
  ASSERT_TRUE(readPointCloudFromBuffer(doubles, ".pcd", cloud, error)) << error;
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud[0].z, 4e6f);
  EXPECT_EQ(cloud[1].x, 0.1f);

  std::string mixed = header("z intensity x y", "2 1 4 8", "I U U F", "1 1 1 1", 1, "ascii") +
                      "-7 200 4000000 0.25\n";
  ASSERT_TRUE(readPointCloudFromBuffer(mixed, ".pcd", cloud, error)) << error;
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud[0].x, 4000000.0f);
  EXPECT_EQ(cloud[0].y, 0.25f);
  EXPECT_EQ(cloud[0].z, -7.0f);
}

TEST(PcdReader, CorruptHeadersAreRefused)
{
  std::string three_points;
  for (int i = 0; i < 9; ++i)
    append(three_points, static_cast<float>(i));
  const std::string bad_files[] = {
      // more points than the data holds
      header("x y z", "4 4 4", "F F F", "1 1 1", 4, "binary") + three_points,
      header("x y z", "4 4 4", "F F F", "1 1 1", 4000000000u, "binary") + three_points,
      header("x y z", "4 4 4", "F F F", "1 1 1", 1000000, "ascii") + "1 2 3\n",
      header("x y z", "4 4 4", "F F F", "1 1 1", 3, "binary_compressed") + "\x10\0\0\0",
      header("x y z", "4 4 4", "F F F", "1 1 1", 3, "binary_compressed") +
          std::string("\xff\xff\xff\x00\x24\x00\x00\x00", 8) + three_points,
      // inconsistent header
      header("x y z", "4 4", "F F F", "1 1 1", 3, "binary") + three_points,
      header("x y z", "4 4 4", "F F", "1 1 1", 3, "binary") + three_points,
      header("x y z", "4 4 3", "F F F", "1 1 1", 3, "binary") + three_points,
      header("x y z", "4 4 4", "F F Q", "1 1 1", 3, "binary") + three_points,
      header("x y z", "4 4 4", "F F F", "1 0 1", 3, "binary") + three_points,
      header("x y z", "4 4 4", "F F F", "1 1 1", 3, "binary_zipped") + three_points,
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 3\n"
      "DATA binary\n" + three_points,
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nPOINTS 3\n" + three_points,
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nGARBAGE 1\nDATA binary\n" +
          three_points,
      // no x, y, z
      header("x y w", "4 4 4", "F F F", "1 1 1", 3, "binary") + three_points,
      // empty, no point
      "",
      header("x y z", "4 4 4", "F F F", "1 1 1", 0, "binary"),
  };
  for (const std::string& file : bad_files) {
    Cloud cloud;
    std::string error;
    EXPECT_FALSE(readPointCloudFromBuffer(file, ".pcd", cloud, error)) << file.substr(0, 200);
    EXPECT_FALSE(error.empty());
    EXPECT_TRUE(cloud.empty());
  }
  // The intact file is read.
  Cloud cloud;
  std::string error;
  ASSERT_TRUE(readPointCloudFromBuffer(
      header("x y z", "4 4 4", "F F F", "1 1 1", 3, "binary") + three_points, ".pcd", cloud,
      error))
      << error;
  EXPECT_EQ(cloud[2].z, 8.0f);
}

TEST(PcdReader, MutatedHeadersNeverCrash)
{
  std::string three_points;
  for (int i = 0; i < 9; ++i)
    append(three_points, static_cast<float>(i));
  const std::string seeds[] = {
      header("x y z", "4 4 4", "F F F", "1 1 1", 3, "binary") + three_points,
      header("x y z", "4 4 4", "F F F", "1 1 1", 3, "ascii") + "0 1 2\n3 4 5\n6 7 8\n"};
  std::mt19937_64 rng(5);
  for (int round = 0; round < 300; ++round) {
    std::string file = seeds[round % 2];
    const std::size_t header_end = file.find("DATA");
    for (int e = 0; e < 2; ++e) {
      const std::size_t at = rng() % (header_end + 8);
      file[at] = "0123456789 \nxyzFIU-"[rng() % 19];
    }
    Cloud cloud;
    std::string error;
    if (readPointCloudFromBuffer(file, ".pcd", cloud, error))
      EXPECT_FALSE(cloud.empty());
    else
      EXPECT_FALSE(error.empty());
  }
}
