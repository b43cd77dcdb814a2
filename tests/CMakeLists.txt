find_package(GTest REQUIRED)
include(GoogleTest)

# The real scans live outside the project; tests that use them skip when the folder is absent.
get_filename_component(PCL_L1SKELETON_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# One executable per test file, linked with the library of its folder.
function(pcl_l1skeleton_add_tests folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    set(target test_${folder}_${name})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${target} PRIVATE ${PCL_L1SKELETON_WARNINGS})
    target_compile_definitions(${target} PRIVATE
      PCL_L1SKELETON_SHARED_DATA_DIR="${PCL_L1SKELETON_SHARED_DATA_DIR}"
      PCL_L1SKELETON_TOOL_DIR="$<TARGET_FILE_DIR:pcl_l1skeleton>/"
      PCL_L1SKELETON_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
    gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT 900 LABELS ${folder})
  endforeach()
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
pcl_l1skeleton_add_tests(unit pcl_l1skeleton)
pcl_l1skeleton_add_tests(io pcl_l1skeleton_io)
pcl_l1skeleton_add_tests(synthetic pcl_l1skeleton_synthetic)
pcl_l1skeleton_add_tests(method pcl_l1skeleton_synthetic pcl_l1skeleton_io)
pcl_l1skeleton_add_tests(cli pcl_l1skeleton_synthetic pcl_l1skeleton_io)
pcl_l1skeleton_add_tests(evaluation pcl_l1skeleton_evaluation pcl_l1skeleton_io)
# The end-to-end test runs the tool, so building it builds the tool too.
if(TARGET pcl_l1_skeleton_metrics AND TARGET test_evaluation_test_metrics_tool)
  add_dependencies(test_evaluation_test_metrics_tool pcl_l1_skeleton_metrics)
endif()

# The benchmark's smoke test runs the tool, so it exists only when the tool does.
if(TARGET pcl_l1_skeleton_bench)
  pcl_l1skeleton_add_tests(bench)
  add_dependencies(test_bench_test_bench_tool pcl_l1_skeleton_bench)
endif()

# --- packaging: the installed CMake package and the ROS package manifest ---------------------
# Installs this build tree into a temporary prefix and builds tests/package/downstream against
# it. Needs the whole build (cmake --build) done first, as any install does.
set(PCL_L1SKELETON_BUILT_TOOLS)
foreach(tool pcl_l1_skeleton pcl_l1_skeleton_synth pcl_l1_skeleton_metrics)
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
