cmake_minimum_required(VERSION 3.16)
# C as well: PCL io (for the tests, the PCL pipeline sample and the viewer) brings VTK, whose
# VTK::mpi target needs FindMPI's MPI::MPI_C.
project(pcl_l1skeleton VERSION 0.1.0 LANGUAGES C CXX)

# L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013) as a PCL-style library.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(PCL_L1SKELETON_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PCL_L1SKELETON_BUILD_TOOLS "Build the command-line tools" ON)
option(PCL_L1SKELETON_BUILD_SAMPLES "Build the samples (PCL pipeline; ROS 1 node when found)" ON)
option(PCL_L1SKELETON_WERROR "Treat compiler warnings as errors" OFF)
option(PCL_L1SKELETON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PCL_L1SKELETON_FUZZ "Build the libFuzzer targets of fuzz/ (clang only)" OFF)

include(GNUInstallDirs)

# Only the PCL modules we use: the core needs common/search/kdtree. The libraries need no
# more: the I/O library reads and writes PCD itself, so that the tools do not load PCL io's
# VTK, OpenNI, pcap and libusb at every start (15 to 60 ms). PCL io is for the tests (PCL's
# reader and writer as references), the PCL pipeline sample and the viewer.
# VTK (pulled in by PCL io) refers to MPI::MPI_C without finding MPI itself.
find_package(MPI QUIET COMPONENTS C)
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
# Debian's PCL and VTK are built without ASan, so their Eigen takes glibc's malloc as
# 16-byte aligned; under ASan (__SANITIZE_ADDRESS__) Eigen would align its blocks by hand
# instead, and a PCL object allocated on one side and freed on the other (a search octree
# held by our class, freed in libpcl_octree) was a bad free. Our code follows the libraries
# it links with; ASan's malloc is 16-byte aligned too.
if(PCL_L1SKELETON_SANITIZE OR PCL_L1SKELETON_FUZZ)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
# Fuzzing instruments every library for coverage and the sanitizers; the fuzz targets add
# libFuzzer's main (fuzz/CMakeLists.txt).
if(PCL_L1SKELETON_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PCL_L1SKELETON_FUZZ needs clang's libFuzzer: configure with "
                        "CC=clang CXX=clang++ (Debian: clang and libclang-rt-dev)")
  endif()
  # Edge coverage everywhere; fuzz/CMakeLists.txt adds comparison tracing where it pays.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined
                      -fsanitize-coverage=inline-8bit-counters,pc-table)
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
target_include_directories(pcl_l1skeleton_headers SYSTEM INTERFACE "$<BUILD_INTERFACE:${PCL_INCLUDE_DIRS}>")
# PCL's variables are names that only mean something after find_package(PCL), so they are
# kept out of the exported interface; pcl_l1skeletonConfig.cmake adds the consumer's own.
target_link_libraries(pcl_l1skeleton_headers INTERFACE
  "$<BUILD_INTERFACE:${PCL_COMMON_LIBRARIES}>" Eigen3::Eigen Boost::boost)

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
# FLANN for users who compile the templates for their own point type (pcl::KdTreeFLANN<PointT>).
target_link_libraries(pcl_l1skeleton PUBLIC pcl_l1skeleton_headers
  "$<BUILD_INTERFACE:${PCL_SEARCH_LIBRARIES};${PCL_KDTREE_LIBRARIES};$<TARGET_NAME_IF_EXISTS:FLANN::FLANN>>")
target_compile_options(pcl_l1skeleton PRIVATE ${PCL_L1SKELETON_WARNINGS})
# A shared library's functions may be replaced by another's of the same name at load time
# (ELF interposition), so by default every call between them goes through the PLT and none
# is inlined: the grid's row lookups of every neighbour query among them. Nothing here is
# meant to be interposed.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pcl_l1skeleton PRIVATE -fno-semantic-interposition)
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_l1skeleton PRIVATE OpenMP::OpenMP_CXX)
endif()
set_target_properties(pcl_l1skeleton PROPERTIES POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# The vector loops of the contraction (sqrt, division and selects on every lane) vectorize
# only when the compiler need not keep errno or floating-point traps exact; neither is read.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${LIB_DIR}/src/contraction/packed_kernels.cpp PROPERTIES
    COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off;-Wno-psabi")
endif()

# --- I/O library: point cloud readers and skeleton graph writers ---------------------------
file(GLOB PCL_L1SKELETON_IO_SOURCES CONFIGURE_DEPENDS ${LIB_DIR}/src/io/*.cpp)
add_library(pcl_l1skeleton_io ${PCL_L1SKELETON_IO_SOURCES})
add_library(pcl_l1skeleton::pcl_l1skeleton_io ALIAS pcl_l1skeleton_io)
target_link_libraries(pcl_l1skeleton_io PUBLIC pcl_l1skeleton_headers)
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

# --- evaluation: skeleton quality against a ground-truth centerline graph ------------------
file(GLOB PCL_L1SKELETON_EVALUATION_SOURCES CONFIGURE_DEPENDS ${LIB_DIR}/src/evaluation/*.cpp)
add_library(pcl_l1skeleton_evaluation ${PCL_L1SKELETON_EVALUATION_SOURCES})
add_library(pcl_l1skeleton::pcl_l1skeleton_evaluation ALIAS pcl_l1skeleton_evaluation)
# Boost.Graph (connected components) is header-only: Boost::boost, through the headers target.
target_link_libraries(pcl_l1skeleton_evaluation PUBLIC pcl_l1skeleton_headers Boost::boost)
target_compile_options(pcl_l1skeleton_evaluation PRIVATE ${PCL_L1SKELETON_WARNINGS})
set_target_properties(pcl_l1skeleton_evaluation PROPERTIES POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# --- command-line tools ---------------------------------------------------------------------
# Each tool is built once its source exists, so the library configures on its own.
if(PCL_L1SKELETON_BUILD_TOOLS AND EXISTS ${LIB_DIR}/tools/pcl_l1_skeleton.cpp)
  add_executable(pcl_l1_skeleton ${LIB_DIR}/tools/pcl_l1_skeleton.cpp
    ${LIB_DIR}/tools/cli_options.cpp ${LIB_DIR}/tools/cli_progress.cpp ${LIB_DIR}/tools/cli_summary.cpp)
  target_link_libraries(pcl_l1_skeleton PRIVATE pcl_l1skeleton pcl_l1skeleton_io)
  target_compile_definitions(pcl_l1_skeleton PRIVATE PCL_L1SKELETON_VERSION="${PROJECT_VERSION}")
  target_compile_options(pcl_l1_skeleton PRIVATE ${PCL_L1SKELETON_WARNINGS})
endif()
if(PCL_L1SKELETON_BUILD_TOOLS AND EXISTS ${LIB_DIR}/tools/pcl_l1_skeleton_synth.cpp)
  add_executable(pcl_l1_skeleton_synth ${LIB_DIR}/tools/pcl_l1_skeleton_synth.cpp)
  target_link_libraries(pcl_l1_skeleton_synth PRIVATE pcl_l1skeleton_synthetic pcl_l1skeleton_io)
  target_compile_options(pcl_l1_skeleton_synth PRIVATE ${PCL_L1SKELETON_WARNINGS})
endif()
if(PCL_L1SKELETON_BUILD_TOOLS AND EXISTS ${LIB_DIR}/tools/pcl_l1_skeleton_metrics.cpp)
  add_executable(pcl_l1_skeleton_metrics ${LIB_DIR}/tools/pcl_l1_skeleton_metrics.cpp)
  target_link_libraries(pcl_l1_skeleton_metrics PRIVATE pcl_l1skeleton_evaluation pcl_l1skeleton_io)
  target_compile_options(pcl_l1_skeleton_metrics PRIVATE ${PCL_L1SKELETON_WARNINGS})
endif()

# --- samples: a PCL pipeline, and the ROS 1 node when roscpp is found ------------------------
if(PCL_L1SKELETON_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()

# The viewer alone needs PCL visualization (VTK rendering), looked for on its own so that a
# PCL without it still builds everything else.
if(PCL_L1SKELETON_BUILD_TOOLS AND EXISTS ${LIB_DIR}/tools/pcl_l1_skeleton_view.cpp)
  find_package(PCL 1.10 QUIET COMPONENTS visualization)
  if(PCL_VISUALIZATION_FOUND)
    file(GLOB PCL_L1SKELETON_VIEW_SOURCES CONFIGURE_DEPENDS ${LIB_DIR}/tools/view_*.cpp)
    add_executable(pcl_l1_skeleton_view ${LIB_DIR}/tools/pcl_l1_skeleton_view.cpp
      ${PCL_L1SKELETON_VIEW_SOURCES})
    target_include_directories(pcl_l1_skeleton_view SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
    target_link_libraries(pcl_l1_skeleton_view PRIVATE pcl_l1skeleton pcl_l1skeleton_io
      ${PCL_VISUALIZATION_LIBRARIES} ${VTK_LIBRARIES})
    target_compile_options(pcl_l1_skeleton_view PRIVATE ${PCL_L1SKELETON_WARNINGS})
  else()
    message(STATUS "PCL visualization not found: pcl_l1_skeleton_view is not built")
  endif()
endif()
if(PCL_L1SKELETON_BUILD_TOOLS AND EXISTS ${LIB_DIR}/tools/pcl_l1_skeleton_report.cpp)
  add_executable(pcl_l1_skeleton_report ${LIB_DIR}/tools/pcl_l1_skeleton_report.cpp)
  target_link_libraries(pcl_l1_skeleton_report PRIVATE pcl_l1skeleton pcl_l1skeleton_evaluation
    pcl_l1skeleton_synthetic pcl_l1skeleton_io)
  target_compile_options(pcl_l1_skeleton_report PRIVATE ${PCL_L1SKELETON_WARNINGS})
  # The pictures come from the viewer, so building the report builds the viewer when it can.
  if(TARGET pcl_l1_skeleton_view)
    add_dependencies(pcl_l1_skeleton_report pcl_l1_skeleton_view)
  endif()
endif()
# The benchmark (docs/benchmark.md) is a development tool: built, never installed. Its default
# real scans are the shared ones the tests use, skipped when absent.
if(PCL_L1SKELETON_BUILD_TOOLS AND EXISTS ${LIB_DIR}/tools/pcl_l1_skeleton_bench.cpp)
  add_executable(pcl_l1_skeleton_bench ${LIB_DIR}/tools/pcl_l1_skeleton_bench.cpp)
  target_link_libraries(pcl_l1_skeleton_bench PRIVATE pcl_l1skeleton pcl_l1skeleton_io
    pcl_l1skeleton_synthetic pcl_l1skeleton_evaluation)
  target_compile_options(pcl_l1_skeleton_bench PRIVATE ${PCL_L1SKELETON_WARNINGS})
  get_filename_component(PCL_L1SKELETON_BENCH_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
  target_compile_definitions(pcl_l1_skeleton_bench PRIVATE
    PCL_L1SKELETON_BENCH_DATA_DIR="${PCL_L1SKELETON_BENCH_DATA_DIR}")
  # The command-line tool it times end to end, when it is built.
  if(TARGET pcl_l1_skeleton)
    target_compile_definitions(pcl_l1_skeleton_bench PRIVATE
      PCL_L1SKELETON_BENCH_CLI="$<TARGET_FILE:pcl_l1_skeleton>")
    add_dependencies(pcl_l1_skeleton_bench pcl_l1_skeleton)
  else()
    target_compile_definitions(pcl_l1_skeleton_bench PRIVATE PCL_L1SKELETON_BENCH_CLI="")
  endif()
endif()

# --- tests ----------------------------------------------------------------------------------
if(PCL_L1SKELETON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The libFuzzer targets, or (with the tests) the replay of their corpora.
add_subdirectory(fuzz)

# --- installation: headers, libraries, tools and a CMake package ---------------------------
# find_package(pcl_l1skeleton) then gives the pcl_l1skeleton:: targets that the ALIASes above
# give in-tree, so a consumer's CMake reads the same in both cases.
include(CMakePackageConfigHelpers)
set(PCL_L1SKELETON_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_l1skeleton)

# The whole tree, impl/*.hpp included: users of their own point type compile the templates.
install(DIRECTORY ${LIB_DIR}/include/pcl_l1skeleton DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Destinations are GNUInstallDirs' (lib, bin), the defaults of install(TARGETS).
install(TARGETS pcl_l1skeleton_headers pcl_l1skeleton pcl_l1skeleton_io pcl_l1skeleton_synthetic
  pcl_l1skeleton_evaluation EXPORT pcl_l1skeletonTargets)
foreach(tool pcl_l1_skeleton pcl_l1_skeleton_synth pcl_l1_skeleton_metrics pcl_l1_skeleton_view)
  if(TARGET ${tool})
    # Finds our shared libraries in the prefix when built with BUILD_SHARED_LIBS.
    set_target_properties(${tool} PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
    install(TARGETS ${tool})
  endif()
endforeach()
install(EXPORT pcl_l1skeletonTargets NAMESPACE pcl_l1skeleton::
  DESTINATION ${PCL_L1SKELETON_CMAKE_DIR})

# A static core carries its private OpenMP link into the export as $<LINK_ONLY:...>, so the
# consumer must find OpenMP too; a shared core hides it.
get_target_property(PCL_L1SKELETON_CORE_TYPE pcl_l1skeleton TYPE)
if(OpenMP_CXX_FOUND AND PCL_L1SKELETON_CORE_TYPE STREQUAL "STATIC_LIBRARY")
  set(PCL_L1SKELETON_NEEDS_OPENMP ON)
else()
  set(PCL_L1SKELETON_NEEDS_OPENMP OFF)
endif()
# A sanitized library makes sanitized users: they need the sanitizer runtimes, and their code
# must allocate Eigen's aligned blocks as ours does (EIGEN_MALLOC_ALREADY_ALIGNED above), so
# that a cloud allocated in our code and freed in theirs is not a bad free.
if(PCL_L1SKELETON_SANITIZE)
  target_compile_options(pcl_l1skeleton_headers INTERFACE
    $<INSTALL_INTERFACE:-fsanitize=address,undefined;-fno-omit-frame-pointer>)
  target_compile_definitions(pcl_l1skeleton_headers INTERFACE
    $<INSTALL_INTERFACE:EIGEN_MALLOC_ALREADY_ALIGNED=1>)
  target_link_options(pcl_l1skeleton_headers INTERFACE
    $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()

configure_package_config_file(cmake/pcl_l1skeletonConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pcl_l1skeletonConfig.cmake
  INSTALL_DESTINATION ${PCL_L1SKELETON_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pcl_l1skeletonConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pcl_l1skeletonConfig.cmake
  ${PROJECT_BINARY_DIR}/pcl_l1skeletonConfigVersion.cmake
  DESTINATION ${PCL_L1SKELETON_CMAKE_DIR})

# package.xml in share/<name> lets catkin find the package; colcon (ament) looks for the
# empty marker file named after the package in the resource index.
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_l1skeleton)
file(WRITE ${PROJECT_BINARY_DIR}/ament_index/pcl_l1skeleton "")
install(FILES ${PROJECT_BINARY_DIR}/ament_index/pcl_l1skeleton
  DESTINATION ${CMAKE_INSTALL_DATADIR}/ament_index/resource_index/packages)
