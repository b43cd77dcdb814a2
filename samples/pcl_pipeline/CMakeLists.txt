# A PCL pipeline: load a PCD, voxel-grid filter, skeletonize, write the skeleton. The library
# itself does not need PCL filters, so they are looked for here only.
find_package(PCL 1.10 QUIET COMPONENTS filters)
if(PCL_FILTERS_FOUND)
  add_executable(pcl_pipeline_example pcl_pipeline_example.cpp)
  target_link_libraries(pcl_pipeline_example PRIVATE pcl_l1skeleton pcl_l1skeleton_io
    ${PCL_FILTERS_LIBRARIES} ${PCL_IO_LIBRARIES})
  target_compile_options(pcl_pipeline_example PRIVATE ${PCL_L1SKELETON_WARNINGS})
else()
  message(STATUS "pcl_l1skeleton: PCL filters not found, pcl_pipeline_example not built")
endif()
