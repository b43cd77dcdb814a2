/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
// PCD headers that PCL 1.13 reads differently from the library's own parser, found by
// fuzz_readers when the library still decoded the data with PCL: PCL would work on a layout
// nobody checked, and with no field at all read out of bounds (pcl::getFieldsList) or
// dereference null. The library now decodes PCD itself, and still refuses each with a
// message, so that it never reads other points from a file than PCL does.

#include <pcl_l1skeleton/io/cloud_io.h>

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <string>

namespace
{
const std::string kHead = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                          "WIDTH 2\nHEIGHT 1\nPOINTS 2\n";

/** \brief readPointCloudFromBuffer on a PCD must refuse it and say why. */
void
expectRefused(const std::string& pcd, const std::string& reason)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::string error;
  EXPECT_FALSE(pcl::l1skeleton::io::readPointCloudFromBuffer(pcd, "pcd", cloud, error)) << pcd;
  EXPECT_TRUE(cloud.empty());
  EXPECT_NE(error.find(reason), std::string::npos) << "expected '" << reason << "' in: " << error;
}
} // namespace

TEST(PcdHeader, AValidFileIsRead)
{
  // The refusals below are about the lines after DATA and repeated keywords, not PCD itself.
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::string error;
  ASSERT_TRUE(pcl::l1skeleton::io::readPointCloudFromBuffer(kHead + "DATA ascii\n1 2 3\n4 5 6\n",
                                                            "pcd", cloud, error))
      << error;
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud[1].z, 6.0f);
}

TEST(PcdHeader, KeywordAfterDataIsRefused)
{
  // The fuzzer's find: COLUMNS without names right after DATA leaves PCL with no field.
  expectRefused(kHead + "DATA ascii\nCOLUMNS\n1 2 3\n4 5 6\n", "'COLUMNS' line follows the DATA");
  // PCL compares prefixes, skips comments and empty lines, and trims blanks first.
  expectRefused(kHead + "DATA ascii\nFIELDSx a\n1 2 3\n4 5 6\n", "'FIELDS' line follows");
  expectRefused(kHead + "DATA ascii\n\n# note\n\v POINTS 1\n1 2 3\n4 5 6\n", "'POINTS' line");
  // A second DATA would move PCL's start of the data.
  expectRefused(kHead + "DATA ascii\nDATA binary\n1 2 3\n4 5 6\n", "'DATA' line follows");
  // Binary data whose first bytes spell a keyword.
  expectRefused(kHead + "DATA binary\nSIZE 8 8 8\n" + std::string(24, '\0'), "'SIZE' line follows");
}

TEST(PcdHeader, LineOfBlanksInTheHeaderIsRefused)
{
  // PCL skips empty lines but stops its header at a line of blanks: it would then read the
  // file with no field and no point (the fuzzer's second find: a null dereference in
  // pcl::PCDReader::read).
  expectRefused("# comment\n  \n" + kHead + "DATA ascii\n1 2 3\n4 5 6\n", "line of blanks");
  expectRefused("VERSION 0.7\r\n\r\n" + kHead + "DATA ascii\n1 2 3\n4 5 6\n", "line of blanks");
  // An empty line is fine for both.
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::string error;
  EXPECT_TRUE(pcl::l1skeleton::io::readPointCloudFromBuffer(
      "# comment\n\n" + kHead + "DATA ascii\n1 2 3\n4 5 6\n", "pcd", cloud, error))
      << error;
}

TEST(PcdHeader, NoPointMeansNoDecoding)
{
  // No WIDTH and no POINTS: no point. The compressed block claims 471 MB uncompressed, which
  // PCL would allocate (the fuzzer's third find, an out-of-memory).
  const std::string block = std::string("\x4b\x00\x00\x00\x48\x1c\x1c\x1c", 8) + std::string(75, '\x1c');
  const auto peakKilobytes = [] {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
  };
  const long before = peakKilobytes();
  expectRefused("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nDATA binary_compressed\n" + block, "no point");
  EXPECT_LT(peakKilobytes() - before, 100L * 1024) << "the reader's peak memory grew by that many KiB";
}

TEST(PcdHeader, RepeatedKeywordIsRefused)
{
  // PCL would keep the three SIZE entries for four fields and read the fourth past its end.
  expectRefused("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nFIELDS x y z w\n"
                "COUNT 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3 4\n",
                "FIELDS appears twice");
  expectRefused("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOLUMNS x y z\n"
                "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n",
                "COLUMNS appears twice");
  expectRefused(kHead + "POINTS 2\nDATA ascii\n1 2 3\n4 5 6\n", "POINTS appears twice");
}
