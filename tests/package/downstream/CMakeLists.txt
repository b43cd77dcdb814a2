# A project that uses an installed pcl_l1skeleton as any user would: found through
# CMAKE_PREFIX_PATH alone, with no include or library paths of its own. C++ only, as most
# users of the algorithm are (the I/O library needs C too: see ../downstream_io).
cmake_minimum_required(VERSION 3.16)
project(pcl_l1skeleton_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(pcl_l1skeleton 0.1 REQUIRED)
message(STATUS "pcl_l1skeleton ${pcl_l1skeleton_VERSION} from ${pcl_l1skeleton_DIR}")
# Every exported target must be there, including those no program below links.
foreach(target pcl_l1skeleton_headers pcl_l1skeleton pcl_l1skeleton_io pcl_l1skeleton_synthetic)
  if(NOT TARGET pcl_l1skeleton::${target})
    message(FATAL_ERROR "pcl_l1skeleton::${target} is not exported")
  endif()
endforeach()
# A second find_package (a common case in larger projects) must be harmless.
find_package(pcl_l1skeleton REQUIRED)

# The public types alone: needs nothing but the headers target and PCL common.
add_executable(headers_app headers_app.cpp)
target_link_libraries(headers_app PRIVATE pcl_l1skeleton::pcl_l1skeleton_headers)

# The algorithm, precompiled for pcl::PointXYZ.
add_executable(skeleton_app main.cpp)
target_link_libraries(skeleton_app PRIVATE pcl_l1skeleton::pcl_l1skeleton)

# The algorithm compiled here for a point type of the user's own.
add_executable(custom_point_app custom_point_app.cpp)
target_link_libraries(custom_point_app PRIVATE pcl_l1skeleton::pcl_l1skeleton)
