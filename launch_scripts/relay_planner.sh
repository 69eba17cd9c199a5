#!/usr/bin/env sh
# Runs the relay_planner node on a host without ROS: ros2-client/RustDDS need no ROS install.
# Usage: launch_scripts/relay_planner.sh [PARAMS_FILE] [extra --ros-args arguments...]
# ROS_DOMAIN_ID is honoured; the binary is found beside the repository (cargo build --release)
# or on PATH.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
bin="${RELAY_PLANNER_BIN:-$here/target/release/relay_planner}"
[ -x "$bin" ] || bin=$(command -v relay_planner || true)
[ -n "$bin" ] || { echo "relay_planner binary not found: run 'cargo build --release' first" >&2; exit 1; }
params="${1:-$here/config/paper.yaml}"
[ $# -gt 0 ] && shift
exec "$bin" node --ros-args --params-file "$params" "$@"
