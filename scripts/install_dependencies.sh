#!/usr/bin/env bash
# Installs everything pcl_l1skeleton needs to build and test on Debian 12, from Debian's
# registry only. Safe to run again: it installs nothing when every package is present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libpcl-dev libeigen3-dev libboost-dev libboost-graph-dev libflann-dev
  libgtest-dev googletest
  python3-catkin-pkg
  # .ci/fuzz.sh: clang and its runtime libraries (libFuzzer, ASan, UBSan)
  clang libclang-rt-dev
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
