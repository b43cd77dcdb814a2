/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * The .xyz / .txt / .csv reader: separators, header line, comments, malformed lines.
 */
#include "io/io_test_utils.h"

#include <pcl_l1skeleton/io/cloud_io.h>

#include <gtest/gtest.h>

using pcl::l1skeleton::io::readPointCloud;
using pcl::l1skeleton::io::readPointCloudFromBuffer;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

namespace
{
Cloud
readText(const std::string& text, const std::string& extension = ".xyz")
{
  Cloud cloud;
  std::string error;
  EXPECT_TRUE(readPointCloudFromBuffer(text, extension, cloud, error)) << error << "\n" << text;
  return cloud;
}

/** The error message when text is refused (empty when it is accepted: the test fails). */
std::string
refusal(const std::string& text, const std::string& extension = ".xyz")
{
  Cloud cloud;
  std::string error;
  EXPECT_FALSE(readPointCloudFromBuffer(text, extension, cloud, error)) << text;
  EXPECT_TRUE(cloud.empty());
  return error;
}

void
expectPoints(const Cloud& cloud, const std::vector<std::array<float, 3>>& points)
{
  ASSERT_EQ(cloud.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(cloud[i].x, points[i][0]) << i;
    EXPECT_EQ(cloud[i].y, points[i][1]) << i;
    EXPECT_EQ(cloud[i].z, points[i][2]) << i;
  }
}

} // namespace

TEST(TextCloud, SpacesTabsCommasMixed)
{
  const std::string text = "1 2 3\n"
                           "4\t5\t6\n"
                           "7,8,9\n"
                           "10, 11 ,12\n"
                           "  13 ,\t14,15  \r\n"
                           "-1.5e2\t \t+2.5   -0\n"
                           "0.1 0.2 0.3 255 128 0\n"  // extra columns ignored
                           "16,17,18,,\n";            // empty trailing columns ignored
  for (const char* extension : {".xyz", ".txt", ".csv", ".TXT"}) {
    SCOPED_TRACE(extension);
    expectPoints(readText(text, extension), {{1, 2, 3},
                                             {4, 5, 6},
                                             {7, 8, 9},
                                             {10, 11, 12},
                                             {13, 14, 15},
                                             {-150, 2.5f, -0.0f},
                                             {0.1f, 0.2f, 0.3f},
                                             {16, 17, 18}});
  }
}

TEST(TextCloud, HeaderCommentsBlankLinesAndByteOrderMark)
{
  expectPoints(readText("x y z\n1 2 3\n"), {{1, 2, 3}});
  expectPoints(readText("X,Y,Z,Red,Green,Blue\n1,2,3,0,0,0\n4,5,6,1,1,1\n", ".csv"),
               {{1, 2, 3}, {4, 5, 6}});
  expectPoints(readText("# exported by a scanner\n\n   \n# x y z\n//X Y Z\n1 2 3 # first\n"
                        "\n# middle comment\n4 5 6\n\n"),
               {{1, 2, 3}, {4, 5, 6}});
  expectPoints(readText("\xEF\xBB\xBFx,y,z\r\n1,2,3\r\n", ".csv"), {{1, 2, 3}});
  expectPoints(readText("7 8 9"), {{7, 8, 9}}); // no final line end
  const Cloud special = readText("nan nan nan\ninf -inf 1\n");
  ASSERT_EQ(special.size(), 2u);
  EXPECT_TRUE(std::isnan(special[0].x));
  EXPECT_TRUE(std::isinf(special[1].x) && special[1].x > 0);
  EXPECT_TRUE(std::isinf(special[1].y) && special[1].y < 0);
  EXPECT_FALSE(special.is_dense);
}

TEST(TextCloud, MalformedLinesAreRefusedWithTheirLineNumber)
{
  EXPECT_NE(refusal("1 2 3\n4 5 6\nfoo bar baz\n7 8 9\n").find("line 3"), std::string::npos);
  EXPECT_NE(refusal("x y z\n1 2 3\n4 5 six\n").find("line 3"), std::string::npos);
  EXPECT_NE(refusal("# c\n\n1 2\n").find("line 3"), std::string::npos);        // 2 columns
  EXPECT_NE(refusal("1 2 3\n4 5\n").find("line 2"), std::string::npos);
  EXPECT_NE(refusal("1,,2,3\n", ".csv").find("line 1"), std::string::npos);    // empty column
  EXPECT_NE(refusal(",1,2,3\n", ".csv").find("line 1"), std::string::npos);
  EXPECT_NE(refusal("x y z\nX Y Z\n1 2 3\n").find("line 2"), std::string::npos); // 2 headers
  EXPECT_NE(refusal("1 2 3\n1e39 0 0\n").find("line 2"), std::string::npos);   // > FLT_MAX
  EXPECT_NE(refusal("1 2 3\n1.2.3 4 5\n").find("line 2"), std::string::npos);
  EXPECT_NE(refusal("1 2 3\n0x10 4 5\n").find("line 2"), std::string::npos);
  EXPECT_NE(refusal("1;2;3\n4;5;6\n").find("line 2"), std::string::npos); // ';' unsupported
  // Only a header, or nothing but comments: no point.
  EXPECT_FALSE(refusal("x y z\n").empty());
  EXPECT_FALSE(refusal("# nothing\n").empty());
}

TEST(TextCloud, ErrorsNameTheFile)
{
  const std::string folder = io_test::freshFolder("text_errors");
  const std::string path = folder + "/bad_points.csv";
  io_test::writeBytes(path, "x,y,z\n1,2,3\n1,2,oops\n");
  Cloud cloud;
  std::string error;
  EXPECT_FALSE(readPointCloud(path, cloud, error));
  EXPECT_NE(error.find("bad_points.csv"), std::string::npos) << error;
  EXPECT_NE(error.find("line 3"), std::string::npos) << error;
  EXPECT_NE(error.find("oops"), std::string::npos) << error;
}

TEST(TextCloud, RandomBytesNeverCrash)
{
  std::mt19937_64 rng(99);
  const char alphabet[] = "0123456789 ,\t\n\r#.-+eE nanifx";
  for (int round = 0; round < 2000; ++round) {
    std::string text(rng() % 200, ' ');
    for (char& c : text)
      c = (round % 2 == 0) ? static_cast<char>(rng() & 0xff) : alphabet[rng() % (sizeof(alphabet) - 1)];
    Cloud cloud;
    std::string error;
    if (readPointCloudFromBuffer(text, ".csv", cloud, error))
      EXPECT_FALSE(cloud.empty());
    else
      EXPECT_FALSE(error.empty());
  }
}
