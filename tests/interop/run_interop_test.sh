#!/usr/bin/env bash
# Writes the skeleton of a synthetic Y with the library (write_interop_skeleton), then reads
# the files back with Open3D and VTK (read_skeleton_files.py). Exits 77 (ctest's SKIP) when
# they are not installed. The temporary folder is removed on any exit.
#
# usage: run_interop_test.sh <write_interop_skeleton> <python3> <read_skeleton_files.py>
set -euo pipefail

if [ $# -ne 3 ]; then
  echo "usage: $0 <write_interop_skeleton> <python3> <read_skeleton_files.py>" >&2
  exit 2
fi
writer=$1
python=$2
reader=$3

tmp=$(mktemp -d "${TMPDIR:-/tmp}/pcl_l1skeleton_interop.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

"$writer" "$tmp"
status=0
"$python" "$reader" "$tmp" || status=$?
exit $status
