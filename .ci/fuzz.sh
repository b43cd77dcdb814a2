#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (ASan + UBSan + coverage) in a build
# folder of their own, then runs each one for a bounded time, starting from its committed
# seed corpus. Fails when a target crashes, breaks one of its checks, leaks, runs out of
# memory or spends longer than the per-input timeout on one input (a hang); the input is
# then saved in the artifacts folder and printed.
#
# Usage: .ci/fuzz.sh [seconds per target, default 30]
# Environment: PCL_L1SKELETON_FUZZ_BUILD_DIR (default build-fuzz), PCL_L1SKELETON_JOBS
# (default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-30}
build=${PCL_L1SKELETON_FUZZ_BUILD_DIR:-build-fuzz}
jobs=${PCL_L1SKELETON_JOBS:-$(nproc)}
targets=(fuzz_skeleton fuzz_readers)

start=$(date +%s)
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPCL_L1SKELETON_FUZZ=ON -DPCL_L1SKELETON_BUILD_TESTS=OFF -DPCL_L1SKELETON_BUILD_TOOLS=OFF
cmake --build "$build" -j"$jobs" --target "${targets[@]}"
echo "fuzz.sh: built in $(( $(date +%s) - start )) s"

failed=()
for target in "${targets[@]}"; do
  work="$build/fuzz_work/$target"
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/artifacts"
  # New inputs go to the scratch corpus (first folder): the committed seeds stay as they are.
  # -timeout: an input slower than that is a hang; -rss_limit_mb: the memory cap of a run.
  if ! "$build/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
      "$work/corpus" "fuzz/corpus/$target" 2>"$work/log.txt"; then
    failed+=("$target")
    tail -n 60 "$work/log.txt"
    echo "fuzz.sh: $target failed; reproduce with: $build/fuzz/$target $work/artifacts/<file>"
    ls -l "$work/artifacts"
  else
    grep -E '^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss_mb)' "$work/log.txt" || true
  fi
done

echo "fuzz.sh: ${#targets[@]} targets, ${seconds} s each, $(( $(date +%s) - start )) s in all"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: FAILED: ${failed[*]}"
  exit 1
fi
