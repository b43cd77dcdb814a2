# Fuzz targets: each fuzz_<name>.cpp defines LLVMFuzzerTestOneInput, and corpus/fuzz_<name>/
# holds its seeds and the inputs that once broke it.
#  - PCL_L1SKELETON_FUZZ=ON (clang): libFuzzer executables, the libraries instrumented with
#    ASan + UBSan + coverage (set up in the top-level CMakeLists.txt); run by .ci/fuzz.sh.
#  - otherwise, with the tests: <target>_replay executables that run the corpus once, as
#    CTest tests labelled fuzz_corpus (they also run in the sanitizer build).
set(PCL_L1SKELETON_FUZZ_TARGETS fuzz_skeleton fuzz_readers)
set(fuzz_skeleton_LIBRARIES pcl_l1skeleton)
set(fuzz_readers_LIBRARIES pcl_l1skeleton_io)

if(PCL_L1SKELETON_FUZZ)
  # Comparison tracing lets libFuzzer guess the keywords and counts of the file formats; in
  # the core it would only slow down the arithmetic (it costs 2 to 3 times there).
  target_compile_options(pcl_l1skeleton_io PRIVATE -fsanitize-coverage=trace-cmp)
endif()

foreach(target ${PCL_L1SKELETON_FUZZ_TARGETS})
  if(PCL_L1SKELETON_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set(executable ${target})
  elseif(PCL_L1SKELETON_BUILD_TESTS)
    set(executable ${target}_replay)
    add_executable(${executable} ${target}.cpp replay_main.cpp)
    add_test(NAME ${target}_corpus
      COMMAND ${executable} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(${target}_corpus PROPERTIES LABELS fuzz_corpus TIMEOUT 600)
  else()
    continue()
  endif()
  target_link_libraries(${executable} PRIVATE ${${target}_LIBRARIES})
  target_compile_options(${executable} PRIVATE ${PCL_L1SKELETON_WARNINGS})
endforeach()
