/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * The ROS 1 node's messages, without a master: the input check against the clouds that
 * pcl::toROSMsg makes and against broken ones, and the three outputs against the skeleton
 * they come from.
 */
#include "skeleton_messages.h"

#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace
{
namespace ros1 = pcl::l1skeleton::ros1;

pcl::Vertices
edge(int a, int b)
{
  pcl::Vertices e;
  e.vertices = {a, b};
  return e;
}

/** \brief A star of three arms around node 0 plus a tail: node 0 has degree 3. */
pcl::CurveSkeleton
makeStar()
{
  pcl::CurveSkeleton s;
  s.nodes.push_back(pcl::PointXYZ(0, 0, 0));
  s.nodes.push_back(pcl::PointXYZ(1, 0, 0));
  s.nodes.push_back(pcl::PointXYZ(0, 2, 0));
  s.nodes.push_back(pcl::PointXYZ(0, 0, 3));
  s.nodes.push_back(pcl::PointXYZ(0, 0, 4));
  s.edges = {edge(0, 1), edge(0, 2), edge(0, 3), edge(3, 4)};
  s.node_type = {pcl::SkeletonNodeType::Junction, pcl::SkeletonNodeType::End,
                 pcl::SkeletonNodeType::End, pcl::SkeletonNodeType::Interior,
                 pcl::SkeletonNodeType::End};
  s.node_branch = {-1, 0, 1, 2, 2};
  s.node_radius = {0.5f, 0.1f, 0.2f, 0.3f, 0.4f};
  s.num_branches = 3;
  return s;
}

std_msgs::Header
header()
{
  std_msgs::Header h;
  h.frame_id = "sensor";
  h.stamp = ros::Time(42, 7);
  h.seq = 3;
  return h;
}

sensor_msgs::PointCloud2
xyzCloud(std::size_t n)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (std::size_t i = 0; i < n; ++i)
    cloud.push_back(pcl::PointXYZ(float(i), 1.0f, 2.0f));
  sensor_msgs::PointCloud2 msg;
  pcl::toROSMsg(cloud, msg);
  return msg;
}

TEST(CheckXYZCloud, AcceptsWhatToROSMsgMakesOrganizedOrNot)
{
  std::string error;
  EXPECT_TRUE(ros1::checkXYZCloud(xyzCloud(5), error)) << error;
  pcl::PointCloud<pcl::PointXYZRGB> organized(4, 3);
  sensor_msgs::PointCloud2 msg;
  pcl::toROSMsg(organized, msg);
  EXPECT_TRUE(ros1::checkXYZCloud(msg, error)) << error;
}

TEST(CheckXYZCloud, RefusesEachBrokenCloudWithItsReason)
{
  const std::map<std::string, std::function<void(sensor_msgs::PointCloud2&)>> breakers = {
      {"no point", [](sensor_msgs::PointCloud2& m) { m.width = 0; }},
      {"no field 'z'", [](sensor_msgs::PointCloud2& m) { m.fields.pop_back(); }},
      {"datatype 8", [](sensor_msgs::PointCloud2& m) {
         m.fields[0].datatype = sensor_msgs::PointField::FLOAT64;
       }},
      {"count 3", [](sensor_msgs::PointCloud2& m) { m.fields[1].count = 3; }},
      {"does not fit in point_step", [](sensor_msgs::PointCloud2& m) {
         m.fields[2].offset = m.point_step - 2;
       }},
      {"row_step", [](sensor_msgs::PointCloud2& m) { m.row_step -= 1; }},
      {"bytes", [](sensor_msgs::PointCloud2& m) { m.data.pop_back(); }},
      {"height", [](sensor_msgs::PointCloud2& m) { m.height = 2; }},
  };
  for (const auto& [reason, breaker] : breakers) {
    sensor_msgs::PointCloud2 msg = xyzCloud(6);
    breaker(msg);
    std::string error;
    EXPECT_FALSE(ros1::checkXYZCloud(msg, error)) << reason;
    EXPECT_NE(error.find(reason), std::string::npos) << reason << ": " << error;
  }
}

TEST(ToNodeCloud, HoldsEveryNodeWithItsAttributesAndTheHeader)
{
  const pcl::CurveSkeleton s = makeStar();
  const sensor_msgs::PointCloud2 msg = ros1::toNodeCloud(s, header());
  EXPECT_EQ(msg.header.frame_id, "sensor");
  EXPECT_EQ(msg.header.stamp, ros::Time(42, 7));
  ASSERT_EQ(msg.height, 1u);
  ASSERT_EQ(msg.width, s.nodes.size());
  EXPECT_TRUE(msg.is_dense);
  std::string error;
  EXPECT_TRUE(ros1::checkXYZCloud(msg, error)) << error;

  // Read back through PCL as any subscriber would.
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromROSMsg(msg, xyz);
  sensor_msgs::PointCloud2ConstIterator<float> radius(msg, "radius");
  sensor_msgs::PointCloud2ConstIterator<std::uint8_t> label(msg, "label");
  sensor_msgs::PointCloud2ConstIterator<std::int32_t> branch(msg, "branch");
  ASSERT_EQ(xyz.size(), s.nodes.size());
  for (std::size_t i = 0; i < s.nodes.size(); ++i, ++radius, ++label, ++branch) {
    EXPECT_EQ(xyz[i].getVector3fMap(), s.nodes[i].getVector3fMap()) << i;
    EXPECT_EQ(*radius, s.node_radius[i]) << i;
    EXPECT_EQ(*label, std::uint8_t(s.node_type[i])) << i;
    EXPECT_EQ(*branch, s.node_branch[i]) << i;
  }
}

TEST(ToNodeCloud, FallsBackToDegreesWhenAttributesAreMissing)
{
  pcl::CurveSkeleton s = makeStar();
  s.node_type.clear();
  s.node_branch.clear();
  s.node_radius.resize(2); // the wrong size counts as missing
  const sensor_msgs::PointCloud2 msg = ros1::toNodeCloud(s, header());
  sensor_msgs::PointCloud2ConstIterator<float> radius(msg, "radius");
  sensor_msgs::PointCloud2ConstIterator<std::uint8_t> label(msg, "label");
  sensor_msgs::PointCloud2ConstIterator<std::int32_t> branch(msg, "branch");
  const std::vector<std::uint8_t> from_degree = {3, 1, 1, 2, 1};
  for (std::size_t i = 0; i < s.nodes.size(); ++i, ++radius, ++label, ++branch) {
    EXPECT_EQ(*radius, 0.0f);
    EXPECT_EQ(*label, from_degree[i]) << i;
    EXPECT_EQ(*branch, -1);
  }
}

TEST(ToEdgeMarker, TwoPointsPerEdgeAtItsNodes)
{
  pcl::CurveSkeleton s = makeStar();
  const visualization_msgs::Marker m = ros1::toEdgeMarker(s, header(), ros1::MarkerSizes{});
  EXPECT_EQ(m.type, visualization_msgs::Marker::LINE_LIST);
  EXPECT_EQ(m.action, visualization_msgs::Marker::ADD);
  EXPECT_EQ(m.header.frame_id, "sensor");
  EXPECT_EQ(m.header.stamp, ros::Time(42, 7));
  EXPECT_EQ(m.pose.orientation.w, 1.0);
  EXPECT_GT(m.color.a, 0.0f);
  ASSERT_EQ(m.points.size(), 2 * s.edges.size());
  for (std::size_t e = 0; e < s.edges.size(); ++e)
    for (int end = 0; end < 2; ++end) {
      const pcl::PointXYZ& p = s.nodes[std::size_t(s.edges[e].vertices[std::size_t(end)])];
      EXPECT_EQ(m.points[2 * e + std::size_t(end)].x, p.x);
      EXPECT_EQ(m.points[2 * e + std::size_t(end)].y, p.y);
      EXPECT_EQ(m.points[2 * e + std::size_t(end)].z, p.z);
    }
  // Automatic width: 0.5% of the nodes' box diagonal, here the box [0,1]x[0,2]x[0,4].
  EXPECT_NEAR(m.scale.x, 0.005 * std::sqrt(1.0 + 4.0 + 16.0), 1e-12);

  ros1::MarkerSizes sizes;
  sizes.line_width = 0.25;
  EXPECT_EQ(ros1::toEdgeMarker(s, header(), sizes).scale.x, 0.25);

  // Edges that do not join existing nodes are left out rather than read out of bounds.
  s.edges.push_back(edge(0, 9));
  s.edges.push_back(edge(-1, 2));
  EXPECT_EQ(ros1::toEdgeMarker(s, header(), sizes).points.size(), 8u);
}

TEST(ToJunctionMarker, OneSphereAtEachNodeOfDegreeThreeOrMore)
{
  pcl::CurveSkeleton s = makeStar();
  visualization_msgs::Marker m = ros1::toJunctionMarker(s, header(), ros1::MarkerSizes{});
  EXPECT_EQ(m.type, visualization_msgs::Marker::SPHERE_LIST);
  EXPECT_NE(m.id, ros1::toEdgeMarker(s, header(), ros1::MarkerSizes{}).id);
  ASSERT_EQ(m.points.size(), 1u);
  EXPECT_EQ(m.points[0].x, 0.0);
  EXPECT_EQ(m.points[0].z, 0.0);
  EXPECT_NEAR(m.scale.x, 0.03 * std::sqrt(21.0), 1e-12);
  EXPECT_EQ(m.scale.x, m.scale.y);
  EXPECT_EQ(m.scale.x, m.scale.z);

  // Node 3 gets two more edges: degree 4, a second junction, in node order.
  s.nodes.push_back(pcl::PointXYZ(5, 5, 5));
  s.nodes.push_back(pcl::PointXYZ(6, 6, 6));
  s.edges.push_back(edge(3, 5));
  s.edges.push_back(edge(6, 3));
  m = ros1::toJunctionMarker(s, header(), ros1::MarkerSizes{});
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_EQ(m.points[1].z, 3.0);

  // A single node: no extent, yet a visible size.
  pcl::CurveSkeleton one;
  one.nodes.push_back(pcl::PointXYZ(1, 1, 1));
  EXPECT_GT(ros1::toEdgeMarker(one, header(), ros1::MarkerSizes{}).scale.x, 0.0);
  EXPECT_TRUE(ros1::toJunctionMarker(one, header(), ros1::MarkerSizes{}).points.empty());
}
} // namespace
