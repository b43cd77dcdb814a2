find_package(GTest REQUIRED)
include(GoogleTest)

# The real scans live outside the project; tests that use them skip when the folder is absent.
get_filename_component(PCL_L1SKELETON_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# Test files that work on inputs of production size: label "large" (ctest -L large, or
# -LE large to leave them out) and a timeout of their own.
set(PCL_L1SKELETON_LARGE_TESTS robustness/test_million_points)
set(PCL_L1SKELETON_LARGE_TEST_TIMEOUT 1200)

# One executable per test file, linked with the library of its folder.
function(pcl_l1skeleton_add_tests folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    set(target test_${folder}_${name})
    set(timeout 900)
    set(large OFF)
    if("${folder}/${name}" IN_LIST PCL_L1SKELETON_LARGE_TESTS)
      set(large ON)
      set(timeout ${PCL_L1SKELETON_LARGE_TEST_TIMEOUT})
    endif()
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${target} PRIVATE ${PCL_L1SKELETON_WARNINGS})
    target_compile_definitions(${target} PRIVATE
      PCL_L1SKELETON_SHARED_DATA_DIR="${PCL_L1SKELETON_SHARED_DATA_DIR}"
      PCL_L1SKELETON_TOOL_DIR="$<TARGET_FILE_DIR:pcl_l1skeleton>/"
      PCL_L1SKELETON_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
    gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT ${timeout} LABELS ${folder})
    if(large)
      # A second label cannot go through gtest_discover_tests (it splits the list into
      # separate properties), so it is set on the discovered tests by a file that CTest
      # reads after the one gtest_discover_tests writes; ${target}_TESTS is their list.
      # A high cost makes a parallel ctest start them first instead of ending on them.
      set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_large.cmake)
      file(WRITE ${label_file} "foreach(t IN LISTS ${target}_TESTS)\n"
        "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${folder};large\" COST 1000)\n"
        "endforeach()\n")
      set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
    endif()
  endforeach()
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
pcl_l1skeleton_add_tests(unit pcl_l1skeleton)
# PCL io: PCL's PCD reader, writer and LZF compressor, the references of our own.
pcl_l1skeleton_add_tests(io pcl_l1skeleton_io ${PCL_IO_LIBRARIES})
pcl_l1skeleton_add_tests(synthetic pcl_l1skeleton_synthetic)
pcl_l1skeleton_add_tests(method pcl_l1skeleton pcl_l1skeleton_synthetic pcl_l1skeleton_evaluation pcl_l1skeleton_io)
pcl_l1skeleton_add_tests(cli pcl_l1skeleton_synthetic pcl_l1skeleton_io)
pcl_l1skeleton_add_tests(evaluation pcl_l1skeleton_evaluation pcl_l1skeleton_io)
# evaluation: runInChild, for the peak memory of a run in its own process.
pcl_l1skeleton_add_tests(robustness pcl_l1skeleton pcl_l1skeleton_synthetic pcl_l1skeleton_io
  pcl_l1skeleton_evaluation)
# The end-to-end test runs the tool, so building it builds the tool too.
if(TARGET pcl_l1_skeleton_metrics AND TARGET test_evaluation_test_metrics_tool)
  add_dependencies(test_evaluation_test_metrics_tool pcl_l1_skeleton_metrics)
endif()
# The cli tests run the built tool: building one of them builds the tool too.
if(TARGET pcl_l1_skeleton)
  file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  foreach(source ${cli_sources})
    get_filename_component(name ${source} NAME_WE)
    add_dependencies(test_cli_${name} pcl_l1_skeleton)
  endforeach()
endif()

# The benchmark's smoke test runs the tool, so it exists only when the tool does.
if(TARGET pcl_l1_skeleton_bench)
  pcl_l1skeleton_add_tests(bench pcl_l1skeleton)
  add_dependencies(test_bench_test_bench_tool pcl_l1_skeleton_bench)
endif()

# --- packaging: the installed CMake package and the ROS package manifest ---------------------
# Installs this build tree into a temporary prefix and builds tests/package/downstream against
# it. Needs the whole build (cmake --build) done first, as any install does.
set(PCL_L1SKELETON_BUILT_TOOLS)
foreach(tool pcl_l1_skeleton pcl_l1_skeleton_synth pcl_l1_skeleton_metrics pcl_l1_skeleton_view)
  if(TARGET ${tool})
    list(APPEND PCL_L1SKELETON_BUILT_TOOLS ${tool})
  endif()
endforeach()
add_test(NAME package_install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.sh
    ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PCL_L1SKELETON_BUILT_TOOLS})
# It builds with -j2 itself.
set_tests_properties(package_install PROPERTIES LABELS package TIMEOUT 600 PROCESSORS 2)

# catkin_pkg comes from Debian's python3-catkin-pkg, so the system interpreter is preferred to
# one earlier on PATH (pyenv, a venv) that would not see it.
find_program(PCL_L1SKELETON_SYSTEM_PYTHON3 python3 HINTS /usr/bin)
add_test(NAME package_xml
  COMMAND ${PCL_L1SKELETON_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package_xml.py
    ${PROJECT_SOURCE_DIR}/package.xml ${PROJECT_NAME} ${PROJECT_VERSION})
set_tests_properties(package_xml PROPERTIES LABELS package TIMEOUT 60)

# --- ROS 1 node: its messages without a master, then the node against a real master ----------
# Without ROS 1 the node test is still registered, and skips (exit 77) saying why.
if(TARGET l1_skeleton_node)
  pcl_l1skeleton_add_tests(ros pcl_l1skeleton_ros)
  add_executable(ros_node_client ros_node/ros_node_client.cpp)
  target_link_libraries(ros_node_client PRIVATE pcl_l1skeleton_ros pcl_l1skeleton_synthetic
    GTest::gtest)
  target_compile_options(ros_node_client PRIVATE ${PCL_L1SKELETON_WARNINGS})
  set(PCL_L1SKELETON_ROS_NODE_TEST_ARGS $<TARGET_FILE:l1_skeleton_node>
    $<TARGET_FILE:ros_node_client> ${PCL_L1SKELETON_SYSTEM_PYTHON3})
else()
  set(PCL_L1SKELETON_ROS_NODE_TEST_ARGS)
endif()
add_test(NAME ros_node COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros_node/run_ros_node_test.sh
  ${PCL_L1SKELETON_ROS_NODE_TEST_ARGS})
set_tests_properties(ros_node PROPERTIES LABELS ros SKIP_RETURN_CODE 77 TIMEOUT 180)

# --- other tools read our skeleton files: Open3D the .ply, VTK the .obj (tests/interop) ----
add_executable(write_interop_skeleton interop/write_interop_skeleton.cpp)
target_link_libraries(write_interop_skeleton PRIVATE pcl_l1skeleton pcl_l1skeleton_io
  pcl_l1skeleton_synthetic)
target_compile_options(write_interop_skeleton PRIVATE ${PCL_L1SKELETON_WARNINGS})
# Debian's interpreter: the Open3D and VTK modules are Debian's (python3-open3d, python3-vtk9).
add_test(NAME interop_skeleton_files
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/run_interop_test.sh
    $<TARGET_FILE:write_interop_skeleton> ${PCL_L1SKELETON_SYSTEM_PYTHON3}
    ${CMAKE_CURRENT_SOURCE_DIR}/interop/read_skeleton_files.py)
set_tests_properties(interop_skeleton_files PROPERTIES LABELS interop SKIP_RETURN_CODE 77
  TIMEOUT 120)

# --- the PCL pipeline sample, run on a synthetic Y ---------------------------------------------
if(TARGET pcl_pipeline_example AND TARGET pcl_l1_skeleton_synth)
  add_test(NAME sample_pcl_pipeline
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/samples/run_pcl_pipeline_example.sh
      $<TARGET_FILE:pcl_l1_skeleton_synth> $<TARGET_FILE:pcl_pipeline_example>)
  set_tests_properties(sample_pcl_pipeline PROPERTIES LABELS samples TIMEOUT 120)
endif()

# --- viewer: pictures rendered off-screen under xvfb-run and read back with Pillow -----------
# The script checks the exit statuses first, then exits 77 (skipped) when xvfb-run or Pillow
# (python3-pil, found by the system interpreter) is missing.
if(TARGET pcl_l1_skeleton_view AND TARGET pcl_l1_skeleton_synth)
  add_test(NAME view_screenshot
    COMMAND ${PCL_L1SKELETON_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/view/check_viewer.py
      $<TARGET_FILE:pcl_l1_skeleton_view> $<TARGET_FILE:pcl_l1_skeleton_synth>
      ${CMAKE_CURRENT_BINARY_DIR}/tmp/view_screenshot)
  set_tests_properties(view_screenshot PROPERTIES LABELS view TIMEOUT 300 SKIP_RETURN_CODE 77)
  # Mesa's software OpenGL driver (swrast_dri.so) leaks a few blocks and is unloaded before
  # LeakSanitizer looks, so the leak cannot be told apart from ours by a suppression (its
  # stack names no loaded module). Leak checking alone is off here; ASan and UBSan stay on.
  if(PCL_L1SKELETON_SANITIZE)
    set_tests_properties(view_screenshot PROPERTIES
      ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
endif()

# --- quality report: the table, the child-process measurements, the tool on one case --------
pcl_l1skeleton_add_tests(view pcl_l1skeleton pcl_l1skeleton_evaluation pcl_l1skeleton_synthetic
  pcl_l1skeleton_io)
if(TARGET pcl_l1_skeleton_report AND TARGET test_view_test_report_tool)
  add_dependencies(test_view_test_report_tool pcl_l1_skeleton_report)
endif()
