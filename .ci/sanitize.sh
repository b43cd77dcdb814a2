#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer
# (PCL_L1SKELETON_SANITIZE=ON) in a build folder of its own and runs the whole CTest suite
# there. Any sanitizer report fails the test that triggered it; leaks are reported too.
#
# Usage: .ci/sanitize.sh
# Environment: PCL_L1SKELETON_SANITIZE_BUILD_DIR (default build-sanitize),
# PCL_L1SKELETON_JOBS (default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."

build=${PCL_L1SKELETON_SANITIZE_BUILD_DIR:-build-sanitize}
jobs=${PCL_L1SKELETON_JOBS:-$(nproc)}

# halt/abort on the first report so that CTest sees a failure, with a symbolized stack.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:halt_on_error=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
# clang, as for the fuzz targets: it compiles the instrumented build about twice as fast as
# GCC. Exported, so that the package test builds its downstream projects with it too (they
# link our instrumented libraries, whose ASan runtime must be clang's).
export CC=clang CXX=clang++

start=$(date +%s)
# Line tables are all a symbolized stack needs, and much cheaper to build than full debug
# information. Without -Werror: the release build of scripts/run_tests.sh (GCC) keeps
# warnings as errors; this build is about what the sanitizers find.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPCL_L1SKELETON_SANITIZE=ON \
  -DPCL_L1SKELETON_WERROR=OFF \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG"
cmake --build "$build" -j"$jobs"
built=$(date +%s)
echo "sanitize.sh: built in $(( built - start )) s"
status=0
ctest --test-dir "$build" -j"$jobs" --output-on-failure --timeout 1800 || status=$?
echo "sanitize.sh: tests ran in $(( $(date +%s) - built )) s, $(( $(date +%s) - start )) s in all"
exit "$status"
