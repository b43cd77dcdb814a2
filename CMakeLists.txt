cmake_minimum_required(VERSION 3.16)
project(pcl_l1skeleton VERSION 0.1.0 LANGUAGES C CXX)

# L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013) as a PCL-style library.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PCL_L1SKELETON_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PCL_L1SKELETON_BUILD_TOOLS "Build the command-line tools" ON)
option(PCL_L1SKELETON_WERROR "Treat compiler warnings as errors" OFF)
option(PCL_L1SKELETON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)

# Only the PCL modules we use: the core needs common/search/kdtree, the I/O library adds io.
find_package(PCL 1.10 REQUIRED COMPONENTS common search kdtree io)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
find_package(OpenMP)

set(PCL_L1SKELETON_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(PCL_L1SKELETON_WERROR)
  list(APPEND PCL_L1SKELETON_WARNINGS -Werror)
endif()

if(PCL_L1SKELETON_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(LIB_DIR ${CMAKE_CURRENT_SOURCE_DIR}/pcl_l1skeleton)
# PCL's include directories are SYSTEM (in the headers target) so that warnings in its
# headers do not drown ours.

# --- headers: the public types, usable without linking the algorithm -----------------------
add_library(pcl_l1skeleton_headers INTERFACE)
add_library(pcl_l1skeleton::pcl_l1skeleton_headers ALIAS pcl_l1skeleton_headers)
target_include_directories(pcl_l1skeleton_headers INTERFACE
  $<BUILD_INTERFACE:${LIB_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(pcl_l1skeleton_headers SYSTEM INTERFACE $<BUILD_INTERFACE:${PCL_INCLUDE_DIRS}>)
target_link_libraries(pcl_l1skeleton_headers INTERFACE
  ${PCL_COMMON_LIBRARIES} Eigen3::Eigen Boost::boost)

# --- core library: the algorithm and its building blocks -----------------------------------
file(GLOB PCL_L1SKELETON_CORE_SOURCES CONFIGURE_DEPENDS
  ${LIB_DIR}/src/*.cpp
  ${LIB_DIR}/src/common/*.cpp
  ${LIB_DIR}/src/contraction/*.cpp
  ${LIB_DIR}/src/branches/*.cpp
  ${LIB_DIR}/src/graph/*.cpp
  ${LIB_DIR}/src/recentering/*.cpp)
add_library(pcl_l1skeleton ${PCL_L1SKELETON_CORE_SOURCES})
add_library(pcl_l1skeleton::pcl_l1skeleton ALIAS pcl_l1skeleton)
target_link_libraries(pcl_l1skeleton
  PUBLIC pcl_l1skeleton_headers ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES})
target_compile_options(pcl_l1skeleton PRIVATE ${PCL_L1SKELETON_WARNINGS})
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_l1skeleton PRIVATE OpenMP::OpenMP_CXX)
endif()
set_target_properties(pcl_l1skeleton PROPERTIES POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# --- I/O library: point cloud readers and skeleton graph writers ---------------------------
file(GLOB PCL_L1SKELETON_IO_SOURCES CONFIGURE_DEPENDS ${LIB_DIR}/src/io/*.cpp)
add_library(pcl_l1skeleton_io ${PCL_L1SKELETON_IO_SOURCES})
add_library(pcl_l1skeleton::pcl_l1skeleton_io ALIAS pcl_l1skeleton_io)
target_link_libraries(pcl_l1skeleton_io PUBLIC pcl_l1skeleton_headers ${PCL_IO_LIBRARIES})
target_compile_options(pcl_l1skeleton_io PRIVATE ${PCL_L1SKELETON_WARNINGS})
set_target_properties(pcl_l1skeleton_io PROPERTIES POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# --- synthetic scans with known centerlines (sample data, tests, quality report) -----------
file(GLOB PCL_L1SKELETON_SYNTHETIC_SOURCES CONFIGURE_DEPENDS ${LIB_DIR}/src/synthetic/*.cpp)
add_library(pcl_l1skeleton_synthetic ${PCL_L1SKELETON_SYNTHETIC_SOURCES})
add_library(pcl_l1skeleton::pcl_l1skeleton_synthetic ALIAS pcl_l1skeleton_synthetic)
target_link_libraries(pcl_l1skeleton_synthetic PUBLIC pcl_l1skeleton_headers)
target_compile_options(pcl_l1skeleton_synthetic PRIVATE ${PCL_L1SKELETON_WARNINGS})
set_target_properties(pcl_l1skeleton_synthetic PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- command-line tools ---------------------------------------------------------------------
if(PCL_L1SKELETON_BUILD_TOOLS)
  add_executable(pcl_l1_skeleton ${LIB_DIR}/tools/pcl_l1_skeleton.cpp)
  target_link_libraries(pcl_l1_skeleton PRIVATE pcl_l1skeleton_io)
  target_compile_options(pcl_l1_skeleton PRIVATE ${PCL_L1SKELETON_WARNINGS})

  add_executable(pcl_l1_skeleton_synth ${LIB_DIR}/tools/pcl_l1_skeleton_synth.cpp)
  target_link_libraries(pcl_l1_skeleton_synth PRIVATE pcl_l1skeleton_synthetic pcl_l1skeleton_io)
  target_compile_options(pcl_l1_skeleton_synth PRIVATE ${PCL_L1SKELETON_WARNINGS})
endif()

# --- tests ----------------------------------------------------------------------------------
if(PCL_L1SKELETON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
