# A project that uses the installed I/O library, found through CMAKE_PREFIX_PATH alone. The
# I/O library needs no PCL io (nor its VTK, whose VTK::mpi would need C enabled): C++ alone.
cmake_minimum_required(VERSION 3.16)
project(pcl_l1skeleton_downstream_io LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(pcl_l1skeleton 0.1 REQUIRED)

add_executable(io_app io_app.cpp)
target_link_libraries(io_app PRIVATE pcl_l1skeleton::pcl_l1skeleton_io)
