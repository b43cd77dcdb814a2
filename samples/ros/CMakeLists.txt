# The ROS 1 node, built only when roscpp and the messages are found. Plain CMake and
# pkg-config, as Debian's ROS 1 packages (libroscpp-dev, ...) ship them: catkin is not needed.
option(PCL_L1SKELETON_BUILD_ROS "Build the ROS 1 node when roscpp is found" ON)
if(NOT PCL_L1SKELETON_BUILD_ROS)
  return()
endif()

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(PCL_L1SKELETON_ROS1 QUIET IMPORTED_TARGET
    roscpp sensor_msgs visualization_msgs rosgraph_msgs)
endif()
# pcl_conversions is header-only; its pkg-config file would link PCL io's whole dependency
# list (OpenNI, Qt, ...) as raw flags, so only its header is looked for and PCL is ours.
find_path(PCL_L1SKELETON_PCL_CONVERSIONS_INCLUDE_DIR pcl_conversions/pcl_conversions.h)
if(NOT PCL_L1SKELETON_ROS1_FOUND OR NOT PCL_L1SKELETON_PCL_CONVERSIONS_INCLUDE_DIR)
  message(STATUS "pcl_l1skeleton: ROS 1 (roscpp, sensor_msgs, visualization_msgs, "
    "pcl_conversions) not found, l1_skeleton_node not built")
  return()
endif()
message(STATUS "pcl_l1skeleton: ROS 1 roscpp ${PCL_L1SKELETON_ROS1_roscpp_VERSION} found, "
  "building l1_skeleton_node")

# Messages and parameters apart from main(), so that the tests link them.
add_library(pcl_l1skeleton_ros STATIC skeleton_messages.cpp node_parameters.cpp)
target_include_directories(pcl_l1skeleton_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(pcl_l1skeleton_ros SYSTEM PUBLIC
  ${PCL_L1SKELETON_PCL_CONVERSIONS_INCLUDE_DIR})
target_link_libraries(pcl_l1skeleton_ros PUBLIC pcl_l1skeleton PkgConfig::PCL_L1SKELETON_ROS1
  ${PCL_IO_LIBRARIES})
target_compile_options(pcl_l1skeleton_ros PRIVATE ${PCL_L1SKELETON_WARNINGS})

add_executable(l1_skeleton_node l1_skeleton_node.cpp)
target_link_libraries(l1_skeleton_node PRIVATE pcl_l1skeleton_ros)
target_compile_options(l1_skeleton_node PRIVATE ${PCL_L1SKELETON_WARNINGS})

# Where rosrun and roslaunch look for a package's executables: lib/<package>/ (catkin's
# CATKIN_PACKAGE_BIN_DESTINATION), whatever the library directory is.
set_target_properties(l1_skeleton_node PROPERTIES
  INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS l1_skeleton_node DESTINATION lib/pcl_l1skeleton)
install(FILES l1_skeleton.launch DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_l1skeleton/launch)
# rosrun and roslaunch search lib/<package> only in the CMAKE_PREFIX_PATH entries that hold
# catkin's marker file: the empty one that catkin itself installs at the root of a prefix.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/catkin_marker/.catkin "")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/catkin_marker/.catkin DESTINATION .)
