/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * pcl_l1_skeleton end to end: every input format, every output format, read back.
 */
#include "cli/cli_test_utils.h"

#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/skeleton_io.h>

#include <gtest/gtest.h>

using namespace cli_test;
using pcl::l1skeleton::io::readPointCloud;
using pcl::l1skeleton::io::writePointCloud;

namespace
{
/** Same coordinates, bit for bit. */
void
expectSameCloud(const pcl::PointCloud<pcl::PointXYZ>& expected,
                const pcl::PointCloud<pcl::PointXYZ>& actual,
                const std::string& what)
{
  ASSERT_EQ(expected.size(), actual.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(expected[i].x, actual[i].x) << what << " point " << i;
    ASSERT_EQ(expected[i].y, actual[i].y) << what << " point " << i;
    ASSERT_EQ(expected[i].z, actual[i].z) << what << " point " << i;
  }
}

/** A Y's skeleton: one piece, no loop, one junction, three ends, every node inside the
 *  tubes (within their radius of the centerline). */
void
expectYSkeleton(const pcl::CurveSkeleton& skeleton)
{
  EXPECT_EQ(countComponents(skeleton.nodes.size(), edgePairs(skeleton)), 1u);
  EXPECT_EQ(skeleton.edges.size() + 1, skeleton.nodes.size()) << "a tree";
  std::size_t junctions = 0, ends = 0;
  for (const pcl::SkeletonNodeType type : skeleton.node_type) {
    junctions += type == pcl::SkeletonNodeType::Junction ? 1 : 0;
    ends += type == pcl::SkeletonNodeType::End ? 1 : 0;
  }
  EXPECT_EQ(junctions, 1u);
  EXPECT_EQ(ends, 3u);
  for (std::size_t v = 0; v < skeleton.nodes.size(); ++v)
    EXPECT_LT(distanceToY(skeleton.nodes[v].getVector3fMap().cast<double>()), kYTubeRadius)
        << "node " << v;
}

class CliFormats : public ::testing::Test
{
protected:
  void
  SetUp() override
  {
    folder_ = freshFolder(::testing::UnitTest::GetInstance()->current_test_info()->name());
    cloud_ = yScan(1000, 7);
  }

  std::string folder_;
  pcl::PointCloud<pcl::PointXYZ> cloud_;
};

} // namespace

TEST_F(CliFormats, EveryInputFormatGivesTheSameSkeleton)
{
  std::string error;
  const std::vector<std::string> written = {"y.pcd", "y_binary.ply", "y.xyz", "y.txt", "y.csv"};
  for (const std::string& name : written)
    ASSERT_TRUE(writePointCloud(folder_ + "/" + name, cloud_, error)) << error;
  writeBytes(folder_ + "/y_ascii.ply", asciiPly(cloud_));
  ASSERT_NE(readBytes(folder_ + "/y_binary.ply").find("format binary_little_endian"),
            std::string::npos);
  ASSERT_NE(readBytes(folder_ + "/y_ascii.ply").find("format ascii"), std::string::npos);

  std::vector<std::string> inputs = written;
  inputs.push_back("y_ascii.ply");
  std::string reference_bytes;
  for (const std::string& name : inputs) {
    SCOPED_TRACE(name);
    const std::string input = folder_ + "/" + name;
    // Every file holds exactly the cloud, so any difference below is the tool's.
    pcl::PointCloud<pcl::PointXYZ> read;
    ASSERT_TRUE(readPointCloud(input, read, error)) << error;
    expectSameCloud(cloud_, read, name);

    const std::string output = folder_ + "/skeleton_from_" + name + ".ply";
    const ToolRun run = runTool({input, output, "--quiet", "--threads", "1"}, folder_, name);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto summary = summaryOf(run.out);
    EXPECT_EQ(summary.at("input"), input);
    EXPECT_EQ(summary.at("output"), output);
    EXPECT_EQ(summaryCount(summary, "input_points"), static_cast<long long>(cloud_.size()));
    EXPECT_EQ(summaryCount(summary, "points_used"), static_cast<long long>(cloud_.size()));
    pcl::CurveSkeleton skeleton;
    expectPlyMatchesSummary(output, summary, skeleton);
    expectYSkeleton(skeleton);

    const std::string bytes = readBytes(output);
    if (reference_bytes.empty())
      reference_bytes = bytes;
    else
      EXPECT_TRUE(bytes == reference_bytes) << "same cloud, same parameters, different skeleton";
  }
}

TEST_F(CliFormats, EveryOutputFormatHoldsTheSameGraph)
{
  std::string error;
  const std::string input = folder_ + "/y.pcd";
  ASSERT_TRUE(writePointCloud(input, cloud_, error)) << error;

  const std::string ply = folder_ + "/skeleton.ply";
  const ToolRun ply_run = runTool({input, ply, "--quiet", "--threads", "1"}, folder_, "ply");
  ASSERT_EQ(ply_run.exit_code, 0) << ply_run.err;
  pcl::CurveSkeleton skeleton;
  expectPlyMatchesSummary(ply, summaryOf(ply_run.out), skeleton);
  ASSERT_FALSE(skeleton.empty());

  // The run is deterministic, so the OBJ and the PCD hold the PLY's graph exactly (both
  // writers print floats that read back as the same value).
  const std::string obj = folder_ + "/skeleton.obj";
  const ToolRun obj_run = runTool({input, obj, "--quiet", "--threads", "1"}, folder_, "obj");
  ASSERT_EQ(obj_run.exit_code, 0) << obj_run.err;
  const auto obj_summary = summaryOf(obj_run.out);
  EXPECT_EQ(obj_summary.at("output"), obj);
  const ObjGraph graph = readObj(obj);
  EXPECT_TRUE(graph.ok);
  EXPECT_EQ(summaryCount(obj_summary, "nodes"), static_cast<long long>(graph.vertices.size()));
  EXPECT_EQ(summaryCount(obj_summary, "edges"), static_cast<long long>(graph.lines.size()));
  ASSERT_EQ(graph.vertices.size(), skeleton.nodes.size());
  for (std::size_t v = 0; v < graph.vertices.size(); ++v)
    EXPECT_EQ(graph.vertices[v], skeleton.nodes[v].getVector3fMap()) << "node " << v;
  EXPECT_EQ(graph.lines, edgePairs(skeleton));

  const std::string pcd = folder_ + "/skeleton.pcd";
  const ToolRun pcd_run = runTool({input, pcd, "--quiet", "--threads", "1"}, folder_, "pcd");
  ASSERT_EQ(pcd_run.exit_code, 0) << pcd_run.err;
  const auto pcd_summary = summaryOf(pcd_run.out);
  pcl::PointCloud<pcl::PointXYZ> nodes;
  ASSERT_TRUE(readPointCloud(pcd, nodes, error)) << error;
  EXPECT_EQ(summaryCount(pcd_summary, "nodes"), static_cast<long long>(nodes.size()));
  expectSameCloud(skeleton.nodes, nodes, "pcd nodes");
  for (const char* key : {"edges", "branches", "junctions", "ends", "components", "loops"})
    EXPECT_EQ(pcd_summary.at(key), obj_summary.at(key)) << key;
}

TEST_F(CliFormats, TorusHasOneLoopAndNoJunction)
{
  std::string error;
  const std::string input = folder_ + "/torus.xyz";
  ASSERT_TRUE(writePointCloud(input, torusScan(3000, 1.0, 0.15, 3), error)) << error;
  const std::string output = folder_ + "/torus.ply";
  const ToolRun run = runTool({input, output, "--quiet", "--threads", "1"}, folder_, "torus");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = summaryOf(run.out);
  pcl::CurveSkeleton skeleton;
  expectPlyMatchesSummary(output, summary, skeleton);
  EXPECT_EQ(summaryCount(summary, "loops"), 1);
  EXPECT_EQ(summaryCount(summary, "components"), 1);
  EXPECT_EQ(summaryCount(summary, "junctions"), 0);
  EXPECT_EQ(summaryCount(summary, "ends"), 0);
  // On the centerline circle, within the tube.
  for (const auto& p : skeleton.nodes)
    EXPECT_LT(std::abs(std::hypot(std::hypot(p.x, p.y) - 1.0, p.z)), 0.15);
}
