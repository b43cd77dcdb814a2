#!/usr/bin/env bash
# Integration test of l1_skeleton_node with a real ROS 1 master: starts rosmaster on a free
# loopback port, checks that the node refuses an invalid parameter, starts the node with
# parameters and a remapped input, and runs the client (ros_node_client.cpp) against it.
# Everything it started is killed by process group on exit, within a bounded time.
#
# usage: run_ros_node_test.sh [<node> <client> [<python3>]]
#   Without arguments (ROS 1 not found at configure time) it exits 77: ctest's SKIP.
set -euo pipefail

skip=77
if [ $# -lt 2 ]; then
  echo "SKIP: ROS 1 (roscpp, sensor_msgs, visualization_msgs, pcl_conversions) was not found" \
    "when configuring; scripts/install_dependencies.sh installs it"
  exit $skip
fi
node=$1
client=$2
python=${3:-/usr/bin/python3}
rosmaster=$(command -v rosmaster || true)
if [ -z "$rosmaster" ]; then
  echo "SKIP: rosmaster not found (Debian package python3-rosmaster)"
  exit $skip
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/pcl_l1skeleton_ros.XXXXXX")
pids=()
# Whether a process group has a member that is not a zombie (a stopped child stays one until
# it is waited for, and kill -0 still reaches it).
group_alive() {
  ps -e -o pgid=,stat= | awk -v g="$1" '$1 == g && $2 !~ /^Z/ { found = 1 } END { exit !found }'
}

# Stops the process groups given: SIGTERM first (not SIGINT, which background jobs of a
# script ignore), SIGKILL for whatever is still there after 5 s; then reaps them.
stop() {
  local pid
  for pid in "$@"; do
    kill -TERM -- "-$pid" 2>/dev/null || true
  done
  for _ in $(seq 50); do
    local alive=0
    for pid in "$@"; do
      group_alive "$pid" && alive=1
    done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  for pid in "$@"; do
    kill -KILL -- "-$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
}
cleanup() {
  [ ${#pids[@]} -eq 0 ] || stop "${pids[@]}"
  rm -rf "$tmp"
}
trap cleanup EXIT

fail() {
  echo "run_ros_node_test: FAIL: $*" >&2
  local log
  for log in "$tmp"/*.log; do
    [ -f "$log" ] && { echo "--- $log" >&2; tail -n 40 "$log" >&2; }
  done
  exit 1
}

# A port that is free now on the loopback interface (the master binds it right after).
port=$("$python" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0))
print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port
# ROS_IP on the loopback makes the master and the nodes bind 127.0.0.1 only.
export ROS_IP=127.0.0.1
unset ROS_HOSTNAME ROS_NAMESPACE
export ROS_HOME=$tmp/ros_home
export ROS_LOG_DIR=$tmp/ros_log

# setsid: each process leads its own group, so the cleanup reaches its children too.
setsid "$rosmaster" --core -p "$port" >"$tmp/master.log" 2>&1 &
pids+=($!)
master_up() {
  "$python" -c "import sys, xmlrpc.client
try:
    code = xmlrpc.client.ServerProxy(sys.argv[1]).getPid('/probe')[0]
except OSError:
    code = 0
sys.exit(0 if code == 1 else 1)" "$ROS_MASTER_URI"
}
for _ in $(seq 100); do
  master_up && break
  sleep 0.2
done
master_up || fail "rosmaster did not answer at $ROS_MASTER_URI within 20 s"
echo "run_ros_node_test: rosmaster up at $ROS_MASTER_URI"

# An invalid parameter: the node must exit with an error naming it, without waiting for data.
status=0
timeout 20 "$node" __name:=l1_skeleton_bad _mu:=0.7 >"$tmp/bad_node.log" 2>&1 || status=$?
[ $status -ne 0 ] && [ $status -ne 124 ] || fail "the node with ~mu 0.7 exited with $status"
grep -q "mu must be in" "$tmp/bad_node.log" || fail "the node's error does not name mu"
echo "run_ros_node_test: the node refuses ~mu 0.7"

# The parameters differ from the class's defaults so that the client sees them applied.
# stdbuf: the node's ROS_INFO lines reach its log as they are written, not at an exit that
# SIGTERM cuts short.
setsid stdbuf -oL "$node" __name:=l1_skeleton input:=/test/cloud \
  _mu:=0.3 _sample_ratio:=0.12 _min_sample_count:=100 _seed:=7 _recentering:=false \
  _threads:=1 _line_width:=0.02 >"$tmp/node.log" 2>&1 &
node_pid=$!
pids+=($node_pid)

status=0
timeout 90 "$client" >"$tmp/client.log" 2>&1 || status=$?
cat "$tmp/client.log"
[ $status -eq 0 ] || fail "the client exited with $status"
group_alive "$node_pid" || fail "the node died"
stop "$node_pid"
grep -q "l1_skeleton: cloud on /test/cloud (frame 'scan_frame'.*: [1-9][0-9]* nodes" \
  "$tmp/node.log" || fail "the node did not log the skeleton of the scan"
echo "run_ros_node_test: ok"
