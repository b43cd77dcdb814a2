<!-- Skeletonize the clouds of a topic with pcl_l1skeleton's ROS 1 node.
     roslaunch pcl_l1skeleton l1_skeleton.launch cloud:=/camera/depth/points
     Outputs: skeleton/nodes (PointCloud2), skeleton/edges and skeleton/junctions (Marker). -->
<launch>
  <arg name="cloud" default="/points" doc="sensor_msgs/PointCloud2 topic to skeletonize"/>
  <arg name="seed" default="0" doc="seed of the random sampling"/>

  <node pkg="pcl_l1skeleton" type="l1_skeleton_node" name="l1_skeleton" output="screen">
    <remap from="input" to="$(arg cloud)"/>
    <!-- Every parameter of pcl::L1MedialSkeleton may be set; unset ones keep the class's
         defaults (the paper's, Table 1). -->
    <param name="mu" value="0.35"/>
    <param name="sample_ratio" value="0.05"/>
    <param name="recentering" value="true"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
