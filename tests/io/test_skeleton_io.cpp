/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * writeSkeleton / readSkeletonPLY: PLY, OBJ and PCD outputs, validation, atomicity.
 */
#include "io/io_test_utils.h"

#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/skeleton_io.h>

#include <gtest/gtest.h>

#include <sstream>

namespace fs = std::filesystem;
using pcl::CurveSkeleton;
using pcl::SkeletonNodeType;
using pcl::l1skeleton::io::readSkeletonPLY;
using pcl::l1skeleton::io::writeSkeleton;

namespace
{
pcl::Vertices
edge(int a, int b)
{
  pcl::Vertices v;
  v.vertices = {a, b};
  return v;
}

/** A Y: junction 0, three branches 0-1-2, 0-3-4, 0-5-6, plus an isolated node 7. */
CurveSkeleton
ySkeleton()
{
  CurveSkeleton skeleton;
  const float xyz[8][3] = {{0, 0, 0},         {0.1f, 1, 0},  {0.2f, 2.5f, 1e-4f},
                           {-1, -1, 0.3f},    {-2, -2.5f, 0}, {1, -1, 12345.678f},
                           {2.25f, -2, -0.5f}, {10, 10, 10}};
  for (const auto& p : xyz)
    skeleton.nodes.push_back(pcl::PointXYZ(p[0], p[1], p[2]));
  skeleton.edges = {edge(0, 1), edge(1, 2), edge(3, 0), edge(3, 4), edge(0, 5), edge(6, 5)};
  skeleton.node_radius = {0.5f, 0.25f, 0.125f, 0.3f, 0.2f, 0.1f, 1e-3f, 0.0f};
  skeleton.node_type = {SkeletonNodeType::Junction, SkeletonNodeType::Interior,
                        SkeletonNodeType::End,      SkeletonNodeType::Interior,
                        SkeletonNodeType::End,      SkeletonNodeType::Interior,
                        SkeletonNodeType::End,      SkeletonNodeType::Isolated};
  skeleton.node_branch = {-1, 0, 0, 1, 1, 2, 2, 3};
  skeleton.num_branches = 4;
  return skeleton;
}

void
expectSameGraph(const CurveSkeleton& expected, const CurveSkeleton& actual)
{
  io_test::expectSamePoints(expected.nodes, actual.nodes);
  ASSERT_EQ(expected.edges.size(), actual.edges.size());
  for (std::size_t e = 0; e < expected.edges.size(); ++e)
    EXPECT_EQ(expected.edges[e].vertices, actual.edges[e].vertices) << "edge " << e;
}

/** Degree-based types, computed here independently of the library. */
std::vector<SkeletonNodeType>
typesFromDegrees(const CurveSkeleton& skeleton)
{
  std::vector<int> degree(skeleton.nodes.size(), 0);
  for (const pcl::Vertices& e : skeleton.edges) {
    ++degree[e.vertices[0]];
    ++degree[e.vertices[1]];
  }
  std::vector<SkeletonNodeType> types;
  for (const int d : degree)
    types.push_back(static_cast<SkeletonNodeType>(std::min(d, 3)));
  return types;
}

/** A tiny OBJ reader for v and l lines, independent of the writer. */
void
parseObj(const std::string& text, CurveSkeleton& skeleton)
{
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      float x, y, z;
      words >> x >> y >> z;
      skeleton.nodes.push_back(pcl::PointXYZ(x, y, z));
    }
    else if (tag == "l") {
      int a, b;
      words >> a >> b;
      skeleton.edges.push_back(edge(a - 1, b - 1));
    }
    else
      EXPECT_TRUE(tag.empty() || tag[0] == '#') << line;
  }
}

/** The header lines of a PLY text, up to end_header. */
std::vector<std::string>
plyHeaderLines(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("comment", 0) != 0)
      lines.push_back(line);
  }
  return lines;
}

} // namespace

TEST(SkeletonIo, PlyRoundTripKeepsGraphAndAttributes)
{
  const std::string folder = io_test::freshFolder("skeleton_ply");
  const CurveSkeleton skeleton = ySkeleton();
  const std::string path = folder + "/y.ply";
  std::string error;
  ASSERT_TRUE(writeSkeleton(path, skeleton, error)) << error;
  // The documented layout, which Open3D's read_line_set, MeshLab and CloudCompare read.
  const std::vector<std::string> expected_header = {
      "ply",           "format ascii 1.0",     "element vertex 8",   "property float x",
      "property float y", "property float z",  "property float radius",
      "property uchar label", "property int branch", "element edge 6",
      "property int vertex1", "property int vertex2"};
  EXPECT_EQ(plyHeaderLines(io_test::readBytes(path)), expected_header);

  CurveSkeleton back;
  back.point_to_node = {1, 2, 3};
  ASSERT_TRUE(readSkeletonPLY(path, back, error)) << error;
  expectSameGraph(skeleton, back);
  EXPECT_EQ(back.node_radius, skeleton.node_radius);
  EXPECT_EQ(back.node_type, skeleton.node_type);
  EXPECT_EQ(back.node_branch, skeleton.node_branch);
  EXPECT_EQ(back.num_branches, 4);
  EXPECT_TRUE(back.point_to_node.empty());
  EXPECT_TRUE(io_test::temporaryFilesIn(folder).empty());
}

TEST(SkeletonIo, EmptyAttributesGetDocumentedDefaults)
{
  const std::string folder = io_test::freshFolder("skeleton_defaults");
  CurveSkeleton skeleton = ySkeleton();
  skeleton.node_radius.clear();
  skeleton.node_type.clear();
  skeleton.node_branch.clear();
  const std::string path = folder + "/bare.ply";
  std::string error;
  ASSERT_TRUE(writeSkeleton(path, skeleton, error)) << error;
  CurveSkeleton back;
  ASSERT_TRUE(readSkeletonPLY(path, back, error)) << error;
  expectSameGraph(skeleton, back);
  EXPECT_EQ(back.node_radius, std::vector<float>(8, 0.0f));
  EXPECT_EQ(back.node_type, typesFromDegrees(skeleton));
  EXPECT_EQ(back.node_branch, std::vector<int>(8, -1));
  EXPECT_EQ(back.num_branches, 0);
}

TEST(SkeletonIo, ReadsOtherPlyLineSetsAndBinaryEncodings)
{
  const std::string folder = io_test::freshFolder("skeleton_other");
  // An Open3D-style line set: no radius, label or branch, double coordinates.
  const std::string open3d = "ply\nformat ascii 1.0\ncomment Created by Open3D\n"
                             "element vertex 3\nproperty double x\nproperty double y\n"
                             "property double z\nelement edge 2\nproperty int vertex1\n"
                             "property int vertex2\nend_header\n0 0 0\n1 0 0\n2 0 0\n0 1\n1 2\n";
  io_test::writeBytes(folder + "/open3d.ply", open3d);
  CurveSkeleton back;
  std::string error;
  ASSERT_TRUE(readSkeletonPLY(folder + "/open3d.ply", back, error)) << error;
  ASSERT_EQ(back.nodes.size(), 3u);
  EXPECT_EQ(back.nodes[2].x, 2.0f);
  ASSERT_EQ(back.edges.size(), 2u);
  EXPECT_EQ(back.node_type, (std::vector<SkeletonNodeType>{SkeletonNodeType::End,
                                                           SkeletonNodeType::Interior,
                                                           SkeletonNodeType::End}));
  EXPECT_EQ(back.node_branch, std::vector<int>(3, -1));

  // The same layout as writeSkeleton's, in binary little endian, bytes written by hand.
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 2\n"
                       "property float x\nproperty float y\nproperty float z\n"
                       "property float radius\nproperty uchar label\nproperty int branch\n"
                       "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const auto put32 = [&binary](std::uint32_t bits) {
    for (int i = 0; i < 4; ++i)
      binary += static_cast<char>((bits >> (8 * i)) & 0xffu);
  };
  const std::uint32_t one = 0x3f800000u, two = 0x40000000u, half = 0x3f000000u;
  put32(one), put32(two), put32(0), put32(half), binary += '\x01', put32(0);
  put32(two), put32(one), put32(0), put32(half), binary += '\x01', put32(0);
  put32(1), put32(0);
  io_test::writeBytes(folder + "/binary.ply", binary);
  ASSERT_TRUE(readSkeletonPLY(folder + "/binary.ply", back, error)) << error;
  ASSERT_EQ(back.nodes.size(), 2u);
  EXPECT_EQ(back.nodes[0].y, 2.0f);
  EXPECT_EQ(back.node_radius, (std::vector<float>{0.5f, 0.5f}));
  EXPECT_EQ(back.node_type, std::vector<SkeletonNodeType>(2, SkeletonNodeType::End));
  EXPECT_EQ(back.node_branch, (std::vector<int>{0, 0}));
  EXPECT_EQ(back.num_branches, 1);
  ASSERT_EQ(back.edges.size(), 1u);
  EXPECT_EQ(back.edges[0].vertices, (pcl::Indices{1, 0}));
}

TEST(SkeletonIo, ReadRefusesBadSkeletonFiles)
{
  const std::string folder = io_test::freshFolder("skeleton_bad");
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                           "property float y\nproperty float z\n";
  const std::string edges = "element edge 1\nproperty int vertex1\nproperty int vertex2\n";
  const std::string bad_files[] = {
      head + edges + "end_header\n0 0 0\n1 1 1\n0 2\n",                  // missing node
      head + edges + "end_header\n0 0 0\n1 1 1\n-1 0\n",                 // negative index
      head + edges + "end_header\n0 0 0\n1 1 1\n1 1\n",                  // self loop
      head + "element edge 1\nproperty float vertex1\nproperty float vertex2\nend_header\n"
             "0 0 0\n1 1 1\n0.5 1\n",                                    // not an integer
      head + "property uchar label\nend_header\n0 0 0 1\n1 1 1 9\n",      // label > 3
      head + "property int branch\nend_header\n0 0 0 1\n1 1 1 -2\n",      // branch < -1
      head + "element edge 1\nproperty int a\nproperty int b\nend_header\n0 0 0\n1 1 1\n0 1\n",
      "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n",                                  // no node
      "ply\nformat ascii 1.0\nelement edge 0\nproperty int vertex1\nend_header\n",
      head + "end_header\n0 0 0\n",                                      // truncated
  };
  int index = 0;
  for (const std::string& file : bad_files) {
    const std::string path = folder + "/bad" + std::to_string(index++) + ".ply";
    io_test::writeBytes(path, file);
    CurveSkeleton back;
    std::string error;
    EXPECT_FALSE(readSkeletonPLY(path, back, error)) << file;
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_TRUE(back.empty());
  }
  CurveSkeleton back;
  std::string error;
  EXPECT_FALSE(readSkeletonPLY(folder + "/missing.ply", back, error));
  EXPECT_NE(error.find("not found"), std::string::npos) << error;
  // The valid variant of the first file is accepted.
  io_test::writeBytes(folder + "/good.ply", head + edges + "end_header\n0 0 0\n1 1 1\n0 1\n");
  EXPECT_TRUE(readSkeletonPLY(folder + "/good.ply", back, error)) << error;
}

TEST(SkeletonIo, ObjHasOneBasedLinesAndPcdHasTheNodes)
{
  const std::string folder = io_test::freshFolder("skeleton_obj_pcd");
  const CurveSkeleton skeleton = ySkeleton();
  std::string error;
  ASSERT_TRUE(writeSkeleton(folder + "/y.obj", skeleton, error)) << error;
  const std::string obj = io_test::readBytes(folder + "/y.obj");
  EXPECT_EQ(obj[0], '#');
  CurveSkeleton parsed;
  parseObj(obj, parsed);
  expectSameGraph(skeleton, parsed);

  ASSERT_TRUE(writeSkeleton(folder + "/y.PCD", skeleton, error)) << error;
  pcl::PointCloud<pcl::PointXYZ> nodes;
  ASSERT_TRUE(pcl::l1skeleton::io::readPointCloud(folder + "/y.PCD", nodes, error)) << error;
  io_test::expectSamePoints(skeleton.nodes, nodes);
  EXPECT_TRUE(io_test::temporaryFilesIn(folder).empty());
}

TEST(SkeletonIo, InvalidSkeletonsAreRefusedAndNothingIsWritten)
{
  const std::string folder = io_test::freshFolder("skeleton_invalid");
  std::vector<CurveSkeleton> bad(7, ySkeleton());
  bad[0].edges.push_back(edge(0, 8));   // node 8 does not exist
  bad[1].edges.push_back(edge(-1, 2));
  bad[2].edges.push_back(edge(3, 3));   // self loop
  bad[3].edges[2].vertices.push_back(4); // three indices
  bad[4].node_radius.pop_back();
  bad[5].node_branch.push_back(0);
  bad[6].clear();                       // no node
  for (std::size_t i = 0; i < bad.size(); ++i) {
    for (const char* extension : {".ply", ".obj", ".pcd"}) {
      const std::string path = folder + "/bad" + std::to_string(i) + extension;
      std::string error;
      EXPECT_FALSE(writeSkeleton(path, bad[i], error)) << i << extension;
      EXPECT_NE(error.find("nothing written"), std::string::npos) << error;
      EXPECT_FALSE(fs::exists(path));
    }
  }
  // An existing file is left as it was by a refused write.
  const std::string path = folder + "/kept.ply";
  std::string error;
  ASSERT_TRUE(writeSkeleton(path, ySkeleton(), error)) << error;
  const std::string before = io_test::readBytes(path);
  EXPECT_FALSE(writeSkeleton(path, bad[0], error));
  EXPECT_EQ(io_test::readBytes(path), before);
  EXPECT_TRUE(io_test::temporaryFilesIn(folder).empty());
}

TEST(SkeletonIo, WriteRefusesUnknownExtensionAndMissingFolder)
{
  const std::string folder = io_test::freshFolder("skeleton_paths");
  std::string error;
  EXPECT_FALSE(writeSkeleton(folder + "/y.dxf", ySkeleton(), error));
  EXPECT_NE(error.find("extension"), std::string::npos) << error;
  EXPECT_FALSE(writeSkeleton(folder + "/nowhere/y.ply", ySkeleton(), error));
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(folder + "/y.dxf"));
  EXPECT_TRUE(io_test::temporaryFilesIn(folder).empty());
}
