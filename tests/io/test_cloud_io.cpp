/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * readPointCloud / writePointCloud: round trips, error cases and atomic writes.
 */
#include "io/io_test_utils.h"

#include <pcl_l1skeleton/io/atomic_file.h>
#include <pcl_l1skeleton/io/cloud_io.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <stdexcept>

#ifndef _WIN32
#include <unistd.h>
#endif

namespace fs = std::filesystem;
using pcl::l1skeleton::io::extensionOf;
using pcl::l1skeleton::io::readPointCloud;
using pcl::l1skeleton::io::readPointCloudFromBuffer;
using pcl::l1skeleton::io::writePointCloud;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

TEST(CloudIo, RoundTripEveryFormatIsExact)
{
  const std::string folder = io_test::freshFolder("roundtrip");
  const Cloud cloud = io_test::randomCloud(1500, 7);
  for (const char* name : {"c.pcd", "c.ply", "c.xyz", "c.txt", "c.csv", "C.PLY", "c.Xyz"}) {
    const std::string path = folder + "/" + name;
    std::string error;
    ASSERT_TRUE(writePointCloud(path, cloud, error)) << error;
    Cloud back;
    ASSERT_TRUE(readPointCloud(path, back, error)) << error;
    SCOPED_TRACE(name);
    io_test::expectSamePoints(cloud, back);
    EXPECT_EQ(back.width, cloud.size());
    EXPECT_EQ(back.height, 1u);
    EXPECT_TRUE(back.is_dense);
  }
  EXPECT_TRUE(io_test::temporaryFilesIn(folder).empty());
}

TEST(CloudIo, NonFinitePointsSurviveEveryFormat)
{
  const std::string folder = io_test::freshFolder("nonfinite");
  Cloud cloud = io_test::randomCloud(20, 3);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  cloud[3] = pcl::PointXYZ(nan, nan, nan);
  cloud[7].y = inf;
  cloud[8].z = -inf;
  for (const char* name : {"n.pcd", "n.ply", "n.xyz", "n.csv"}) {
    const std::string path = folder + "/" + name;
    std::string error;
    ASSERT_TRUE(writePointCloud(path, cloud, error)) << error;
    Cloud back;
    ASSERT_TRUE(readPointCloud(path, back, error)) << error;
    SCOPED_TRACE(name);
    io_test::expectSamePoints(cloud, back);
    EXPECT_FALSE(back.is_dense);
  }
}

TEST(CloudIo, OrganizedPcdKeepsWidthHeightAndNaNs)
{
  const std::string folder = io_test::freshFolder("organized");
  Cloud cloud(5, 4); // width 5, height 4
  for (std::size_t i = 0; i < cloud.size(); ++i)
    cloud[i] = pcl::PointXYZ(0.5f * static_cast<float>(i), -1.0f, static_cast<float>(i % 3));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.at(1, 2) = pcl::PointXYZ(nan, nan, nan);
  cloud.at(4, 3) = pcl::PointXYZ(nan, nan, nan);
  cloud.is_dense = false;
  const std::string path = folder + "/organized.pcd";
  std::string error;
  ASSERT_TRUE(writePointCloud(path, cloud, error)) << error;
  Cloud back;
  ASSERT_TRUE(readPointCloud(path, back, error)) << error;
  EXPECT_EQ(back.width, 5u);
  EXPECT_EQ(back.height, 4u);
  EXPECT_TRUE(back.isOrganized());
  EXPECT_FALSE(back.is_dense);
  io_test::expectSamePoints(cloud, back);
  EXPECT_TRUE(std::isnan(back.at(1, 2).x));
  EXPECT_TRUE(std::isnan(back.at(4, 3).z));
}

TEST(CloudIo, ReadRefusesUnknownMissingFolderAndEmptyFiles)
{
  const std::string folder = io_test::freshFolder("read_errors");
  Cloud cloud = io_test::randomCloud(3, 1);
  std::string error;
  // Unknown extensions, even when the file exists.
  io_test::writeBytes(folder + "/points.las", "1 2 3\n");
  EXPECT_FALSE(readPointCloud(folder + "/points.las", cloud, error));
  EXPECT_NE(error.find("points.las"), std::string::npos) << error;
  EXPECT_NE(error.find("extension"), std::string::npos) << error;
  EXPECT_TRUE(cloud.empty());
  io_test::writeBytes(folder + "/noextension", "1 2 3\n");
  EXPECT_FALSE(readPointCloud(folder + "/noextension", cloud, error));
  // Missing file.
  EXPECT_FALSE(readPointCloud(folder + "/missing.ply", cloud, error));
  EXPECT_NE(error.find("missing.ply"), std::string::npos) << error;
  EXPECT_NE(error.find("not found"), std::string::npos) << error;
  // A folder with a cloud extension.
  for (const char* name : {"folder.ply", "folder.pcd", "folder.xyz"}) {
    fs::create_directories(folder + "/" + name);
    EXPECT_FALSE(readPointCloud(folder + "/" + name, cloud, error)) << name;
    EXPECT_NE(error.find("folder"), std::string::npos) << error;
  }
  // Empty files and files without point.
  for (const char* name : {"empty.ply", "empty.pcd", "empty.xyz", "empty.txt", "empty.csv"}) {
    io_test::writeBytes(folder + "/" + name, "");
    EXPECT_FALSE(readPointCloud(folder + "/" + name, cloud, error)) << name;
    EXPECT_NE(error.find(name), std::string::npos) << error;
  }
  io_test::writeBytes(folder + "/comments.xyz", "# only a comment\n\n   \n");
  EXPECT_FALSE(readPointCloud(folder + "/comments.xyz", cloud, error));
  EXPECT_NE(error.find("no point"), std::string::npos) << error;
  io_test::writeBytes(folder + "/novertex.ply",
                      "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                      "property float y\nproperty float z\nend_header\n");
  EXPECT_FALSE(readPointCloud(folder + "/novertex.ply", cloud, error));
  EXPECT_NE(error.find("no point"), std::string::npos) << error;
}

#ifndef _WIN32
TEST(CloudIo, ReadRefusesUnreadableFile)
{
  if (geteuid() == 0)
    GTEST_SKIP() << "root reads files whatever their permissions";
  const std::string folder = io_test::freshFolder("unreadable");
  const std::string path = folder + "/secret.xyz";
  io_test::writeBytes(path, "1 2 3\n");
  fs::permissions(path, fs::perms::none);
  Cloud cloud;
  std::string error;
  EXPECT_FALSE(readPointCloud(path, cloud, error));
  EXPECT_NE(error.find("secret.xyz"), std::string::npos) << error;
  fs::permissions(path, fs::perms::owner_all);
}
#endif

TEST(CloudIo, WriteRefusesMissingFolderUnknownExtensionAndEmptyCloud)
{
  const std::string folder = io_test::freshFolder("write_errors");
  const Cloud cloud = io_test::randomCloud(10, 2);
  std::string error;
  for (const char* name : {"x.pcd", "x.ply", "x.xyz", "x.csv"}) {
    const std::string path = folder + "/missing_folder/" + name;
    EXPECT_FALSE(writePointCloud(path, cloud, error)) << name;
    EXPECT_NE(error.find("missing_folder"), std::string::npos) << error;
    EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(folder + "/missing_folder"));
  }
  EXPECT_FALSE(writePointCloud(folder + "/x.las", cloud, error));
  EXPECT_NE(error.find("extension"), std::string::npos) << error;
  EXPECT_FALSE(writePointCloud(folder + "/x.ply", Cloud(), error));
  EXPECT_NE(error.find("empty"), std::string::npos) << error;
  fs::create_directories(folder + "/taken.ply");
  EXPECT_FALSE(writePointCloud(folder + "/taken.ply", cloud, error));
  EXPECT_TRUE(fs::is_directory(folder + "/taken.ply"));
  EXPECT_FALSE(writePointCloud(folder + "/", cloud, error));
  // Nothing was left behind by any failure.
  EXPECT_TRUE(io_test::temporaryFilesIn(folder).empty());
  EXPECT_FALSE(fs::exists(folder + "/x.ply"));
  EXPECT_FALSE(fs::exists(folder + "/x.las"));
}

TEST(CloudIo, ExistingTargetIsReplacedOnlyOnSuccess)
{
  const std::string folder = io_test::freshFolder("replace");
  const std::string path = folder + "/target.ply";
  const Cloud first = io_test::randomCloud(50, 11);
  const Cloud second = io_test::randomCloud(80, 12);
  std::string error;
  ASSERT_TRUE(writePointCloud(path, first, error)) << error;
  const std::string first_bytes = io_test::readBytes(path);

  // A refused write leaves the old file.
  EXPECT_FALSE(writePointCloud(path, Cloud(), error));
  EXPECT_EQ(io_test::readBytes(path), first_bytes);

  // A writer that fails half-way, or throws, leaves the old file and no temporary file.
  using pcl::l1skeleton::io::writeStreamAtomically;
  EXPECT_FALSE(writeStreamAtomically(
      path,
      [](std::ostream& out, std::string& write_error) {
        out << "half a file";
        write_error = "simulated failure";
        return false;
      },
      error));
  EXPECT_NE(error.find("simulated failure"), std::string::npos) << error;
  EXPECT_EQ(io_test::readBytes(path), first_bytes);
  EXPECT_FALSE(writeStreamAtomically(
      path,
      [](std::ostream& out, std::string&) -> bool {
        out << "half a file";
        throw std::runtime_error("simulated exception");
      },
      error));
  EXPECT_NE(error.find("simulated exception"), std::string::npos) << error;
  EXPECT_EQ(io_test::readBytes(path), first_bytes);
  EXPECT_TRUE(io_test::temporaryFilesIn(folder).empty());

  // The temporary file is where the documentation says, and is gone after success.
  const std::string temporary = pcl::l1skeleton::io::temporaryPathFor(path);
  EXPECT_EQ(fs::path(temporary).parent_path(), fs::path(path).parent_path());
  EXPECT_EQ(fs::path(temporary).filename().string().rfind(".target.ply.tmp.", 0), 0u);
  bool temporary_seen = false;
  EXPECT_TRUE(writeStreamAtomically(
      path,
      [&](std::ostream& out, std::string&) {
        temporary_seen = fs::exists(temporary);
        out << "new content";
        return true;
      },
      error))
      << error;
  EXPECT_TRUE(temporary_seen);
  EXPECT_EQ(io_test::readBytes(path), "new content");
  EXPECT_FALSE(fs::exists(temporary));

  // A successful cloud write replaces it.
  ASSERT_TRUE(writePointCloud(path, second, error)) << error;
  Cloud back;
  ASSERT_TRUE(readPointCloud(path, back, error)) << error;
  io_test::expectSamePoints(second, back);
  EXPECT_TRUE(io_test::temporaryFilesIn(folder).empty());
}

TEST(CloudIo, ExtensionOf)
{
  EXPECT_EQ(extensionOf("a/b/cloud.PLY"), ".ply");
  EXPECT_EQ(extensionOf("cloud.Pcd"), ".pcd");
  EXPECT_EQ(extensionOf("archive.tar.gz"), ".gz");
  EXPECT_EQ(extensionOf("noextension"), "");
  EXPECT_EQ(extensionOf("folder.d/noextension"), "");
  EXPECT_EQ(extensionOf(".hidden"), "");
  EXPECT_EQ(extensionOf("trailing."), "");
  EXPECT_EQ(extensionOf(""), "");
}

TEST(CloudIo, BufferReaderMatchesFileReader)
{
  const std::string folder = io_test::freshFolder("buffer");
  const Cloud cloud = io_test::randomCloud(200, 5);
  for (const char* extension : {".pcd", ".ply", ".xyz", ".txt", ".csv"}) {
    const std::string path = folder + "/b" + extension;
    std::string error;
    ASSERT_TRUE(writePointCloud(path, cloud, error)) << error;
    const std::string bytes = io_test::readBytes(path);
    for (const std::string& spelling :
         {std::string(extension), std::string(extension + 1), std::string("X") + extension}) {
      Cloud back;
      const bool ok = readPointCloudFromBuffer(bytes, spelling, back, error);
      if (spelling[0] == 'X') { // "X.ply" is not an extension
        EXPECT_FALSE(ok);
        continue;
      }
      ASSERT_TRUE(ok) << spelling << ": " << error;
      io_test::expectSamePoints(cloud, back);
    }
  }
  Cloud back;
  std::string error;
  EXPECT_FALSE(readPointCloudFromBuffer("1 2 3\n", ".las", back, error));
  EXPECT_FALSE(readPointCloudFromBuffer("", ".xyz", back, error));
  EXPECT_FALSE(readPointCloudFromBuffer("", ".pcd", back, error));
  EXPECT_FALSE(readPointCloudFromBuffer("", ".ply", back, error));
}
