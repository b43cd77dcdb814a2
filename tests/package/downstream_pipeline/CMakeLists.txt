# The PCL pipeline sample (samples/pcl_pipeline) built against an installed pcl_l1skeleton as a
# user would build it: our package for the skeleton, PCL's own for the voxel grid and the PCD
# reader. PCL io brings VTK, whose VTK::mpi needs MPI::MPI_C, which FindMPI makes only when C
# is enabled (on Debian and Ubuntu).
cmake_minimum_required(VERSION 3.16)
project(pcl_l1skeleton_downstream_pipeline LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(pcl_l1skeleton 0.1 REQUIRED)
find_package(PCL REQUIRED COMPONENTS filters io)

add_executable(pcl_pipeline_example
  ${CMAKE_CURRENT_SOURCE_DIR}/../../../samples/pcl_pipeline/pcl_pipeline_example.cpp)
target_link_libraries(pcl_pipeline_example PRIVATE pcl_l1skeleton::pcl_l1skeleton
  pcl_l1skeleton::pcl_l1skeleton_io ${PCL_FILTERS_LIBRARIES} ${PCL_IO_LIBRARIES})
