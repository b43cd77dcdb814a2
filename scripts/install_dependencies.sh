#!/usr/bin/env bash
# Installs everything pcl_l1skeleton needs to build and test on Debian 12, from Debian's
# registry only. Safe to run again: it installs nothing when every package is present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libpcl-dev libeigen3-dev libboost-dev libboost-graph-dev libflann-dev
  libgtest-dev googletest
  python3-catkin-pkg
  # .ci/fuzz.sh and .ci/sanitize.sh: clang, its runtime libraries (libFuzzer, ASan, UBSan)
  # and its OpenMP runtime (without it clang builds the library single-threaded)
  clang libclang-rt-dev libomp-dev
  # ROS 1 node (samples/ros) and its test against a real master (tests/ros_node)
  libroscpp-dev libsensor-msgs-dev libvisualization-msgs-dev libpcl-conversions-dev
  python3-rosmaster python3-roslaunch
  # Other tools read our skeleton files (tests/interop): Open3D the .ply, VTK the .obj
  python3-open3d python3-vtk9 python3-numpy
  # pcl_l1_skeleton_view's pictures: an X server without a screen and Mesa's software
  # OpenGL to render in it, Pillow for the test that reads them back.
  xvfb xauth libgl1-mesa-dri python3-pil
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all ${#packages[@]} packages already installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
echo "install_dependencies: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
