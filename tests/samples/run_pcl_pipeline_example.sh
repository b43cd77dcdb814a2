#!/usr/bin/env bash
# Runs samples/pcl_pipeline/pcl_pipeline_example on a synthetic Y written as PCD by
# pcl_l1_skeleton_synth, and checks its summary against the skeleton PLY it wrote: as many
# nodes and edges as the file's elements, fewer points after the voxel grid, and the Y's one
# junction. A missing input must fail with a message naming it.
#
# usage: run_pcl_pipeline_example.sh <pcl_l1_skeleton_synth> <pcl_pipeline_example>
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: $0 <pcl_l1_skeleton_synth> <pcl_pipeline_example>" >&2
  exit 2
fi
synth=$1
example=$2

tmp=$(mktemp -d "${TMPDIR:-/tmp}/pcl_l1skeleton_pipeline.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() {
  echo "run_pcl_pipeline_example: FAIL: $*" >&2
  exit 1
}

"$synth" y "$tmp/y.pcd" --points 4000 --seed 3 >/dev/null
"$example" "$tmp/y.pcd" "$tmp/y_skeleton.ply" >"$tmp/summary" || fail "the example failed"
cat "$tmp/summary"
value() { sed -n "s/^$1 //p" "$tmp/summary"; }
header() { sed -n "s/^element $1 //p" "$tmp/y_skeleton.ply"; }

[ "$(value input_points)" = 4000 ] || fail "input_points is not 4000"
[ "$(value filtered_points)" -lt 4000 ] || fail "the voxel grid removed no point"
[ "$(value nodes)" = "$(header vertex)" ] || fail "nodes differs from the PLY's vertex count"
[ "$(value edges)" = "$(header edge)" ] || fail "edges differs from the PLY's edge count"
[ "$(value junctions)" = 1 ] || fail "the Y's skeleton has $(value junctions) junctions, not 1"
# Junction labels (3) in the PLY: the 5th column of the vertex rows.
labels=$(awk '/^end_header/ { body = 1; next } body && NF == 6 && $5 == 3' \
  "$tmp/y_skeleton.ply" | wc -l)
[ "$labels" = 1 ] || fail "the PLY has $labels junction nodes, not 1"

# Leaf size 0 skips the filter.
"$example" "$tmp/y.pcd" "$tmp/raw.obj" 0 >"$tmp/summary" || fail "the example failed with leaf 0"
[ "$(value filtered_points)" = 4000 ] || fail "leaf size 0 filtered points"
[ -s "$tmp/raw.obj" ] || fail "no .obj written"

status=0
"$example" "$tmp/missing.pcd" "$tmp/out.ply" 2>"$tmp/error" || status=$?
[ $status -eq 1 ] || fail "a missing input exited with $status, not 1"
grep -q "missing.pcd" "$tmp/error" || fail "the error does not name the missing input"
status=0
"$example" "$tmp/y.pcd" "$tmp/out.ply" -1 2>"$tmp/error" || status=$?
[ $status -eq 2 ] || fail "a negative leaf size exited with $status, not 2"
echo "run_pcl_pipeline_example: ok"
