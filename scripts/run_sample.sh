#!/usr/bin/env bash
# Installs the dependencies, builds the project, makes the project's own sample scan (a
# noisy, one-sided scan of a figure with limbs, from the synthetic generator) and
# skeletonizes it, writing the skeleton as PLY (MeshLab, CloudCompare, Open3D) and OBJ.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target pcl_l1_skeleton pcl_l1_skeleton_synth

mkdir -p build/sample
./build/pcl_l1_skeleton_synth figure build/sample/figure_scan.ply \
  --points 20000 --degrade noise --views 2 --seed 1 --truth build/sample/figure_truth.ply
./build/pcl_l1_skeleton build/sample/figure_scan.ply build/sample/figure_skeleton.ply
./build/pcl_l1_skeleton build/sample/figure_scan.ply build/sample/figure_skeleton.obj --quiet > /dev/null
echo "sample scan:      build/sample/figure_scan.ply"
echo "skeleton written: build/sample/figure_skeleton.ply and build/sample/figure_skeleton.obj"
