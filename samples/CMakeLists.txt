# Samples: the library in a PCL pipeline, and a ROS 1 node (built only when ROS 1 is found).
add_subdirectory(pcl_pipeline)
add_subdirectory(ros)
