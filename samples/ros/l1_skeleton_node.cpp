/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * l1_skeleton_node: a ROS 1 node that skeletonizes each sensor_msgs/PointCloud2 received on
 * `input` and publishes the skeleton in the input's frame and stamp:
 *   skeleton/nodes      sensor_msgs/PointCloud2 (x, y, z, radius, label, branch)
 *   skeleton/edges      visualization_msgs/Marker LINE_LIST, two points per edge
 *   skeleton/junctions  visualization_msgs/Marker SPHERE_LIST, one point per junction
 * Parameters (private, ~name) are those of pcl::L1MedialSkeleton; see node_parameters.h and
 * docs/pcl_ros_usage.md. A cloud that cannot be skeletonized is reported with ROS_ERROR and
 * nothing is published for it.
 */
#include "node_parameters.h"
#include "skeleton_messages.h"

#include <pcl_l1skeleton/curve_skeleton.h>
#include <pcl_l1skeleton/l1_medial_skeleton.h>

#include <pcl_conversions/pcl_conversions.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/Marker.h>

#include <exception>
#include <string>

namespace
{
namespace ros1 = pcl::l1skeleton::ros1;

class L1SkeletonNode
{
public:
  L1SkeletonNode(ros::NodeHandle& nh,
                 const pcl::L1MedialSkeleton<pcl::PointXYZ>& skeletonizer,
                 const ros1::MarkerSizes& sizes)
  : skeletonizer_(skeletonizer), sizes_(sizes)
  {
    // Latched: a skeleton takes long to compute, and a viewer started later still sees the
    // last one.
    nodes_pub_ = nh.advertise<sensor_msgs::PointCloud2>("skeleton/nodes", 1, true);
    edges_pub_ = nh.advertise<visualization_msgs::Marker>("skeleton/edges", 1, true);
    junctions_pub_ = nh.advertise<visualization_msgs::Marker>("skeleton/junctions", 1, true);
    // Queue of one: when scans come faster than skeletons, the newest scan is the one to do.
    input_sub_ = nh.subscribe("input", 1, &L1SkeletonNode::onCloud, this);
  }

private:
  void
  onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg)
  {
    const std::string what = "cloud on " + input_sub_.getTopic() + " (frame '" +
                             msg->header.frame_id + "', stamp " +
                             std::to_string(msg->header.stamp.toSec()) + ")";
    std::string error;
    if (!ros1::checkXYZCloud(*msg, error)) {
      ROS_ERROR("l1_skeleton: cannot skeletonize the %s: %s", what.c_str(), error.c_str());
      return;
    }
    try {
      pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
      pcl::fromROSMsg(*msg, *cloud);
      const ros::WallTime start = ros::WallTime::now();
      skeletonizer_.setInputCloud(cloud);
      pcl::CurveSkeleton skeleton;
      if (!skeletonizer_.compute(skeleton) || skeleton.empty()) {
        ROS_ERROR("l1_skeleton: skeletonization of the %s (%zu points) failed; the reason is "
                  "the PCL error printed on the standard error",
                  what.c_str(), cloud->size());
        return;
      }
      const double seconds = (ros::WallTime::now() - start).toSec();

      const visualization_msgs::Marker junctions =
          ros1::toJunctionMarker(skeleton, msg->header, sizes_);
      nodes_pub_.publish(ros1::toNodeCloud(skeleton, msg->header));
      edges_pub_.publish(ros1::toEdgeMarker(skeleton, msg->header, sizes_));
      junctions_pub_.publish(junctions);
      ROS_INFO("l1_skeleton: %s, %zu points: %zu nodes, %zu edges, %zu junctions, %d branches "
               "in %.2f s",
               what.c_str(), cloud->size(), skeleton.nodes.size(), skeleton.edges.size(),
               junctions.points.size(), skeleton.num_branches, seconds);
    }
    catch (const std::exception& e) {
      ROS_ERROR("l1_skeleton: skeletonization of the %s failed: %s", what.c_str(), e.what());
    }
  }

  pcl::L1MedialSkeleton<pcl::PointXYZ> skeletonizer_;
  ros1::MarkerSizes sizes_;
  ros::Publisher nodes_pub_;
  ros::Publisher edges_pub_;
  ros::Publisher junctions_pub_;
  ros::Subscriber input_sub_;
};
} // namespace

int
main(int argc, char** argv)
{
  ros::init(argc, argv, "l1_skeleton");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");

  pcl::L1MedialSkeleton<pcl::PointXYZ> skeletonizer;
  ros1::MarkerSizes sizes;
  std::string error;
  if (!ros1::loadParameters(private_nh, skeletonizer, sizes, error)) {
    ROS_FATAL("l1_skeleton: %s", error.c_str());
    return 1;
  }
  L1SkeletonNode node(nh, skeletonizer, sizes);
  ros::spin();
  return 0;
}
