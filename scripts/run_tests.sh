#!/usr/bin/env bash
# Installs the dependencies, builds everything with warnings as errors and runs the whole
# test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install_dependencies.sh
cmake -S . -B build-tests -DCMAKE_BUILD_TYPE=Release -DPCL_L1SKELETON_WERROR=ON
cmake --build build-tests -j"$(nproc)"
ctest --test-dir build-tests -j"$(nproc)" --output-on-failure --timeout 900
