/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * The ROS 1 side of the node's integration test, run by run_ros_node_test.sh once a master
 * and l1_skeleton_node (named /l1_skeleton, `input` remapped to /test/cloud, parameters given
 * on its command line) are up. It checks the parameter loader against the real parameter
 * server, then talks to the node: a cloud without z must give a ROS_ERROR on /rosout and no
 * output; the scan of a synthetic Y must give the three outputs in the scan's frame and stamp,
 * identical to the skeleton computed here with the parameters read from the server.
 */
#include "node_parameters.h"
#include "skeleton_messages.h"

#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>
#include <pcl_l1skeleton/synthetic/degradation.h>
#include <pcl_l1skeleton/synthetic/scan.h>
#include <pcl_l1skeleton/synthetic/shapes.h>

#include <pcl_conversions/pcl_conversions.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <visualization_msgs/Marker.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
namespace ros1 = pcl::l1skeleton::ros1;
namespace synthetic = pcl::l1skeleton::synthetic;
using Skeleton = pcl::L1MedialSkeleton<pcl::PointXYZ>;

const std::string kNode = "/l1_skeleton";
const std::string kInput = "/test/cloud";

/** \brief Spin until done() or timeout seconds (wall clock) have passed. */
bool
waitFor(const std::function<bool()>& done, double timeout)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    if (done())
      return true;
    ros::WallDuration(0.01).sleep();
  }
  ros::spinOnce();
  return done();
}

/** \brief The parameters the script gave the node, read with plain ros::param::get and applied
 *  with the setters (not through loadParameters, which is under test). */
void
configureFromServer(Skeleton& s)
{
  double number = 0.0;
  int integer = 0;
  bool flag = false;
  ASSERT_TRUE(ros::param::get(kNode + "/mu", number));
  s.setMu(number);
  ASSERT_TRUE(ros::param::get(kNode + "/sample_ratio", number));
  s.setSampleRatio(number);
  ASSERT_TRUE(ros::param::get(kNode + "/min_sample_count", integer));
  s.setMinSampleCount(integer);
  ASSERT_TRUE(ros::param::get(kNode + "/seed", integer));
  s.setSeed(static_cast<std::uint64_t>(integer));
  ASSERT_TRUE(ros::param::get(kNode + "/recentering", flag));
  s.setRecentering(flag);
  ASSERT_TRUE(ros::param::get(kNode + "/threads", integer));
  s.setNumberOfThreads(integer);
}

TEST(NodeParameters, LoadsWhatTheServerHoldsAndKeepsTheDefaultsElse)
{
  Skeleton expected;
  configureFromServer(expected);
  const Skeleton defaults;
  // The script must set values that differ from the defaults, or this checks nothing.
  ASSERT_NE(expected.getMu(), defaults.getMu());
  ASSERT_NE(expected.getSampleRatio(), defaults.getSampleRatio());
  ASSERT_NE(expected.getMinSampleCount(), defaults.getMinSampleCount());
  ASSERT_NE(expected.getSeed(), defaults.getSeed());
  ASSERT_NE(expected.getRecentering(), defaults.getRecentering());

  Skeleton loaded;
  ros1::MarkerSizes sizes;
  std::string error;
  ASSERT_TRUE(ros1::loadParameters(ros::NodeHandle(kNode), loaded, sizes, error)) << error;
  EXPECT_EQ(loaded.getMu(), expected.getMu());
  EXPECT_EQ(loaded.getSampleRatio(), expected.getSampleRatio());
  EXPECT_EQ(loaded.getMinSampleCount(), expected.getMinSampleCount());
  EXPECT_EQ(loaded.getSeed(), expected.getSeed());
  EXPECT_EQ(loaded.getRecentering(), expected.getRecentering());
  EXPECT_EQ(loaded.getNumberOfThreads(), expected.getNumberOfThreads());
  double line_width = 0.0;
  ASSERT_TRUE(ros::param::get(kNode + "/line_width", line_width));
  EXPECT_EQ(sizes.line_width, line_width);
  EXPECT_EQ(sizes.junction_size, 0.0);
  // Not set by the script: the class's defaults.
  EXPECT_EQ(loaded.getInitialRadiusFactor(), defaults.getInitialRadiusFactor());
  EXPECT_EQ(loaded.getMinRelativeRadiusGrowth(), defaults.getMinRelativeRadiusGrowth());
  EXPECT_EQ(loaded.getBranchThreshold(), defaults.getBranchThreshold());
  EXPECT_EQ(loaded.getMaxStages(), defaults.getMaxStages());
  EXPECT_EQ(loaded.getDensityWeighting(), defaults.getDensityWeighting());
  EXPECT_EQ(loaded.getAttractionWeight(), defaults.getAttractionWeight());
}

/** \brief loadParameters on a namespace holding one parameter; error gets the message. */
bool
loadOne(const std::string& ns, const std::string& name, const XmlRpc::XmlRpcValue& value,
        Skeleton& skeleton, std::string& error)
{
  ros::param::set(ns + "/" + name, value);
  ros1::MarkerSizes sizes;
  const bool ok = ros1::loadParameters(ros::NodeHandle(ns), skeleton, sizes, error);
  ros::param::del(ns + "/" + name);
  return ok;
}

TEST(NodeParameters, RejectsWrongTypesAndInvalidValuesNamingTheParameter)
{
  std::string error;
  Skeleton s;
  const Skeleton defaults;
  EXPECT_FALSE(loadOne("/bad_type", "mu", XmlRpc::XmlRpcValue("high"), s, error));
  EXPECT_NE(error.find("/bad_type/mu"), std::string::npos) << error;
  // roscpp's getParam(int&) would round 2.5; the loader refuses it.
  EXPECT_FALSE(loadOne("/bad_int", "sigma_smoothing_k", XmlRpc::XmlRpcValue(2.5), s, error));
  EXPECT_NE(error.find("/bad_int/sigma_smoothing_k"), std::string::npos) << error;
  EXPECT_FALSE(loadOne("/bad_bool", "recentering", XmlRpc::XmlRpcValue(1), s, error));
  EXPECT_NE(error.find("/bad_bool/recentering"), std::string::npos) << error;
  EXPECT_FALSE(loadOne("/bad_range", "mu", XmlRpc::XmlRpcValue(0.7), s, error));
  EXPECT_NE(error.find("mu"), std::string::npos) << error;
  EXPECT_FALSE(loadOne("/bad_seed", "seed", XmlRpc::XmlRpcValue(-1), s, error));
  EXPECT_NE(error.find("/bad_seed/seed"), std::string::npos) << error;
  EXPECT_FALSE(loadOne("/bad_weight", "attraction_weight", XmlRpc::XmlRpcValue("mean"), s, error));
  EXPECT_NE(error.find("/bad_weight/attraction_weight"), std::string::npos) << error;
  EXPECT_FALSE(loadOne("/bad_width", "line_width", XmlRpc::XmlRpcValue(-0.1), s, error));
  EXPECT_NE(error.find("line_width"), std::string::npos) << error;
  // Each failure left the skeleton as it was.
  EXPECT_EQ(s.getMu(), defaults.getMu());
  EXPECT_EQ(s.getSigmaSmoothingK(), defaults.getSigmaSmoothingK());
  EXPECT_EQ(s.getSeed(), defaults.getSeed());

  // Accepted forms: an integer for a double, a 64-bit seed as digits, the other weight.
  Skeleton t;
  ASSERT_TRUE(loadOne("/ok_int", "initial_radius_factor", XmlRpc::XmlRpcValue(1), t, error))
      << error;
  EXPECT_EQ(t.getInitialRadiusFactor(), 1.0);
  ASSERT_TRUE(loadOne("/ok_seed", "seed", XmlRpc::XmlRpcValue("18446744073709551615"), t, error))
      << error;
  EXPECT_EQ(t.getSeed(), std::numeric_limits<std::uint64_t>::max());
  EXPECT_FALSE(loadOne("/big_seed", "seed", XmlRpc::XmlRpcValue("18446744073709551616"), t, error));
  ASSERT_TRUE(
      loadOne("/ok_weight", "attraction_weight", XmlRpc::XmlRpcValue("gaussian_mean"), t, error))
      << error;
  EXPECT_EQ(t.getAttractionWeight(), pcl::l1skeleton::AttractionWeight::GaussianMean);
}

/** \brief What the node published, and its errors on /rosout. */
class NodeOutputs
{
public:
  explicit NodeOutputs(ros::NodeHandle& nh)
  {
    nodes_sub_ = nh.subscribe("/skeleton/nodes", 10, &NodeOutputs::onNodes, this);
    edges_sub_ = nh.subscribe("/skeleton/edges", 10, &NodeOutputs::onEdges, this);
    junctions_sub_ = nh.subscribe("/skeleton/junctions", 10, &NodeOutputs::onJunctions, this);
    rosout_sub_ = nh.subscribe("/rosout", 100, &NodeOutputs::onLog, this);
  }

  bool
  connected() const
  {
    return nodes_sub_.getNumPublishers() > 0 && edges_sub_.getNumPublishers() > 0 &&
           junctions_sub_.getNumPublishers() > 0;
  }

  std::size_t
  received() const
  {
    return nodes.size() + edges.size() + junctions.size();
  }

  std::vector<sensor_msgs::PointCloud2> nodes;
  std::vector<visualization_msgs::Marker> edges;
  std::vector<visualization_msgs::Marker> junctions;
  std::vector<std::string> errors;

private:
  void
  onNodes(const sensor_msgs::PointCloud2::ConstPtr& msg)
  {
    nodes.push_back(*msg);
  }
  void
  onEdges(const visualization_msgs::Marker::ConstPtr& msg)
  {
    edges.push_back(*msg);
  }
  void
  onJunctions(const visualization_msgs::Marker::ConstPtr& msg)
  {
    junctions.push_back(*msg);
  }
  void
  onLog(const rosgraph_msgs::Log::ConstPtr& msg)
  {
    if (msg->name == kNode && msg->level >= rosgraph_msgs::Log::ERROR)
      errors.push_back(msg->msg);
  }

  ros::Subscriber nodes_sub_, edges_sub_, junctions_sub_, rosout_sub_;
};

pcl::PointCloud<pcl::PointXYZ>
scanOfY()
{
  const pcl::l1skeleton::Points points =
      synthetic::makeScan(synthetic::makeY(), 3000, synthetic::Degradation{}, 11);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const Eigen::Vector3d& p : points)
    cloud.push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  return cloud;
}

TEST(Node, ReportsABadCloudAndSkeletonizesAScanInItsFrameAndStamp)
{
  ros::NodeHandle nh;
  NodeOutputs outputs(nh);
  ros::Publisher input = nh.advertise<sensor_msgs::PointCloud2>(kInput, 1);
  ASSERT_TRUE(waitFor([&] { return input.getNumSubscribers() > 0 && outputs.connected(); }, 30))
      << "the node did not connect to " << kInput << " and its three outputs";

  // A cloud without z: the node must say so on /rosout and publish nothing. It is sent again
  // until the error arrives, because our /rosout subscription connects on its own time.
  sensor_msgs::PointCloud2 bad;
  bad.header.frame_id = "bad_frame";
  sensor_msgs::PointCloud2Modifier(bad).setPointCloud2Fields(
      2, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32);
  sensor_msgs::PointCloud2Modifier(bad).resize(10);
  for (int attempt = 0; attempt < 20 && outputs.errors.empty(); ++attempt) {
    input.publish(bad);
    waitFor([&] { return !outputs.errors.empty(); }, 1.0);
  }
  ASSERT_FALSE(outputs.errors.empty())
      << "no ROS_ERROR from " << kNode << " on /rosout for a cloud without z";
  // The errors of bad clouds still on their way arrive before the scan is sent.
  waitFor([] { return false; }, 1.0);
  EXPECT_NE(outputs.errors.front().find("no field 'z'"), std::string::npos)
      << outputs.errors.front();
  EXPECT_NE(outputs.errors.front().find(kInput), std::string::npos) << outputs.errors.front();
  EXPECT_EQ(outputs.received(), 0u) << "the node published something for a bad cloud";

  const pcl::PointCloud<pcl::PointXYZ> cloud = scanOfY();
  sensor_msgs::PointCloud2 scan;
  pcl::toROSMsg(cloud, scan);
  scan.header.frame_id = "scan_frame";
  scan.header.stamp = ros::Time(1234, 5678);
  const std::size_t errors_before = outputs.errors.size();
  input.publish(scan);
  ASSERT_TRUE(waitFor(
      [&] {
        return !outputs.nodes.empty() && !outputs.edges.empty() && !outputs.junctions.empty();
      },
      45))
      << "the node did not publish the skeleton within 45 s";
  // Let anything published twice arrive too.
  waitFor([] { return false; }, 0.3);
  ASSERT_EQ(outputs.nodes.size(), 1u);
  ASSERT_EQ(outputs.edges.size(), 1u);
  ASSERT_EQ(outputs.junctions.size(), 1u);
  const sensor_msgs::PointCloud2& nodes = outputs.nodes.front();
  const visualization_msgs::Marker& edges = outputs.edges.front();
  const visualization_msgs::Marker& junctions = outputs.junctions.front();
  for (const std_msgs::Header* header : {&nodes.header, &edges.header, &junctions.header}) {
    EXPECT_EQ(header->frame_id, scan.header.frame_id);
    EXPECT_EQ(header->stamp, scan.header.stamp);
  }
  EXPECT_EQ(edges.type, visualization_msgs::Marker::LINE_LIST);
  EXPECT_EQ(junctions.type, visualization_msgs::Marker::SPHERE_LIST);
  double line_width = 0.0;
  ASSERT_TRUE(ros::param::get(kNode + "/line_width", line_width));
  EXPECT_EQ(edges.scale.x, line_width);

  // The same skeleton, computed here with the parameters on the server.
  Skeleton skeletonizer;
  configureFromServer(skeletonizer);
  skeletonizer.setInputCloud(cloud.makeShared());
  pcl::CurveSkeleton expected;
  ASSERT_TRUE(skeletonizer.compute(expected));
  int expected_junctions = 0;
  for (const pcl::SkeletonNodeType type : expected.node_type)
    expected_junctions += type == pcl::SkeletonNodeType::Junction;
  ASSERT_GE(expected_junctions, 1) << "the Y's skeleton has no junction: the test shows nothing";

  ASSERT_GT(nodes.width * nodes.height, 0u);
  ASSERT_EQ(std::size_t(nodes.width) * nodes.height, expected.nodes.size());
  ASSERT_EQ(edges.points.size(), 2 * expected.edges.size());
  EXPECT_EQ(junctions.points.size(), std::size_t(expected_junctions));
  sensor_msgs::PointCloud2ConstIterator<float> x(nodes, "x"), y(nodes, "y"), z(nodes, "z");
  sensor_msgs::PointCloud2ConstIterator<std::uint8_t> label(nodes, "label");
  for (std::size_t i = 0; i < expected.nodes.size(); ++i, ++x, ++y, ++z, ++label) {
    EXPECT_EQ(*x, expected.nodes[i].x) << "node " << i;
    EXPECT_EQ(*y, expected.nodes[i].y) << "node " << i;
    EXPECT_EQ(*z, expected.nodes[i].z) << "node " << i;
    EXPECT_EQ(*label, std::uint8_t(expected.node_type[i])) << "node " << i;
  }
  for (std::size_t e = 0; e < expected.edges.size(); ++e) {
    const pcl::PointXYZ& a = expected.nodes[std::size_t(expected.edges[e].vertices[0])];
    EXPECT_EQ(edges.points[2 * e].x, double(a.x)) << "edge " << e;
    EXPECT_EQ(edges.points[2 * e].y, double(a.y)) << "edge " << e;
    EXPECT_EQ(edges.points[2 * e].z, double(a.z)) << "edge " << e;
  }
  EXPECT_EQ(outputs.errors.size(), errors_before) << "the node reported an error for the scan";
}
} // namespace

int
main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "l1_skeleton_test_client", ros::init_options::AnonymousName);
  if (!ros::master::check()) {
    std::fprintf(stderr, "no ROS master at %s\n", ros::master::getURI().c_str());
    return 1;
  }
  // Keeps the node's connections alive across the tests.
  ros::NodeHandle nh;
  // The node sets its private parameters in ros::init and advertises after loading them, so
  // once its topics are on the master the parameters are there too.
  const bool advertised = waitFor(
      [] {
        ros::master::V_TopicInfo topics;
        ros::master::getTopics(topics);
        for (const ros::master::TopicInfo& topic : topics)
          if (topic.name == "/skeleton/junctions")
            return true;
        return false;
      },
      30);
  if (!advertised) {
    std::fprintf(stderr, "%s did not advertise /skeleton/junctions within 30 s\n", kNode.c_str());
    return 1;
  }
  return RUN_ALL_TESTS();
}
