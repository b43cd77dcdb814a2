#!/usr/bin/env bash
# Installs a pcl_l1skeleton build tree into a temporary prefix, checks the installed files,
# then configures, builds and runs the projects tests/package/downstream, downstream_io and
# downstream_pipeline (the PCL pipeline sample) against that prefix with CMAKE_PREFIX_PATH as
# their only setting. The temporary folder is removed on any exit.
#
# usage: install_test.sh <cmake> <build dir> <source dir> <tool>...
#   <tool>... the command-line tools the build made, which must be installed in bin/
set -euo pipefail

if [ $# -lt 3 ]; then
  echo "usage: $0 <cmake> <build dir> <source dir> <tool>..." >&2
  exit 2
fi
cmake=$1
build=$2
source=$3
shift 3
tools=("$@")

tmp=$(mktemp -d "${TMPDIR:-/tmp}/pcl_l1skeleton_package.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

fail() {
  echo "install_test: FAIL: $*" >&2
  exit 1
}

# Runs a command quietly, showing its output only when it fails.
run() {
  local log=$tmp/log
  if ! "$@" >"$log" 2>&1; then
    cat "$log" >&2
    fail "command failed: $*"
  fi
}

echo "install_test: installing $build into $prefix"
run "$cmake" --install "$build" --prefix "$prefix"

# Every public header, impl/*.hpp included, installed unchanged.
count=0
while IFS= read -r -d '' header; do
  relative=${header#"$source/pcl_l1skeleton/include/"}
  cmp -s "$header" "$prefix/include/$relative" || fail "header $relative not installed"
  count=$((count + 1))
done < <(find "$source/pcl_l1skeleton/include/pcl_l1skeleton" -type f -print0)
[ "$count" -gt 0 ] || fail "no header found under $source/pcl_l1skeleton/include"

package_dir=$prefix/lib/cmake/pcl_l1skeleton
for file in pcl_l1skeletonConfig.cmake pcl_l1skeletonConfigVersion.cmake pcl_l1skeletonTargets.cmake; do
  [ -f "$package_dir/$file" ] || fail "$package_dir/$file missing"
done
# An installed package must not point back into the build or the source tree.
if grep -rlF -e "$build" -e "$source" "$package_dir" >/dev/null; then
  grep -rnF -e "$build" -e "$source" "$package_dir" >&2
  fail "the installed CMake package refers to the build or source tree"
fi

cmp -s "$source/package.xml" "$prefix/share/pcl_l1skeleton/package.xml" ||
  fail "share/pcl_l1skeleton/package.xml missing or different from package.xml"
marker=$prefix/share/ament_index/resource_index/packages/pcl_l1skeleton
[ -f "$marker" ] && [ ! -s "$marker" ] || fail "ament index marker $marker missing or not empty"

for tool in "${tools[@]}"; do
  [ -x "$prefix/bin/$tool" ] || fail "tool $tool not installed in bin/"
done

# Configures tests/package/<project> (again, when already done), checks that it found the
# package in the prefix, then builds the targets given.
build_downstream() {
  local project=$1
  shift
  local binary=$tmp/$project
  echo "install_test: configuring $project"
  run "$cmake" -S "$source/tests/package/$project" -B "$binary" -DCMAKE_PREFIX_PATH="$prefix"
  local found
  found=$(sed -n 's/^pcl_l1skeleton_DIR:PATH=//p' "$binary/CMakeCache.txt")
  [ "$found" = "$package_dir" ] || fail "$project found pcl_l1skeleton in '$found', not in $package_dir"
  echo "install_test: building $project: $*"
  run "$cmake" --build "$binary" --target "$@" -j2
}

# Builds the programs given in tests/package/<project> and runs each with a scratch folder.
downstream() {
  local project=$1
  build_downstream "$@"
  shift
  mkdir -p "$tmp/scratch"
  local program
  for program in "$@"; do
    echo "install_test: running $project/$program"
    "$tmp/$project/$program" "$tmp/scratch" || fail "$project/$program failed"
  done
}

# The headers program alone first: it needs nothing but the installed headers and PCL
# common, so a failure there is the package's, not the algorithm's.
downstream downstream headers_app
downstream downstream_io io_app
downstream downstream skeleton_app custom_point_app

# The PCL pipeline sample, compiled against the prefix and run on a scan that the installed
# synthetic-scan tool writes.
build_downstream downstream_pipeline pcl_pipeline_example
if [ -x "$prefix/bin/pcl_l1_skeleton_synth" ]; then
  mkdir -p "$tmp/scratch"
  run "$prefix/bin/pcl_l1_skeleton_synth" y "$tmp/scratch/y.pcd" --points 3000
  echo "install_test: running downstream_pipeline/pcl_pipeline_example"
  run "$tmp/downstream_pipeline/pcl_pipeline_example" "$tmp/scratch/y.pcd" "$tmp/scratch/y.ply"
  grep -q "^element edge [1-9]" "$tmp/scratch/y.ply" || fail "the pipeline wrote no edge"
fi

# The ROS 1 node, when the build made it: where rosrun and roslaunch look (lib/<package>),
# with its libraries found from there, and its launch file.
if [ -x "$build/samples/ros/l1_skeleton_node" ]; then
  node=$prefix/lib/pcl_l1skeleton/l1_skeleton_node
  [ -x "$node" ] || fail "l1_skeleton_node not installed in lib/pcl_l1skeleton/"
  if ldd "$node" | grep -q "not found"; then
    ldd "$node" >&2
    fail "l1_skeleton_node does not find its libraries in the prefix"
  fi
  [ -f "$prefix/share/pcl_l1skeleton/launch/l1_skeleton.launch" ] ||
    fail "share/pcl_l1skeleton/launch/l1_skeleton.launch missing"
  # roslaunch, as a user would call it on the installed package, resolves the launch file to
  # the installed node with its remapping and parameters (no master needed for that).
  if command -v roslaunch >/dev/null; then
    launch=(env CMAKE_PREFIX_PATH="$prefix" ROS_PACKAGE_PATH="$prefix/share"
      ROS_HOME="$tmp/ros_home" roslaunch)
    run "${launch[@]}" --args l1_skeleton pcl_l1skeleton l1_skeleton.launch cloud:=/scan
    grep -qF "$node input:=/scan __name:=l1_skeleton" "$tmp/log" ||
      { cat "$tmp/log" >&2; fail "roslaunch does not run the installed node"; }
    run "${launch[@]}" --dump-params pcl_l1skeleton l1_skeleton.launch
    grep -qF "/l1_skeleton/mu: 0.35" "$tmp/log" ||
      { cat "$tmp/log" >&2; fail "roslaunch does not give the node its parameters"; }
    echo "install_test: roslaunch finds the installed node"
  fi
fi
echo "install_test: ok"
