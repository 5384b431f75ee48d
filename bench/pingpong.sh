#!/usr/bin/env bash
# The transport floor of a lock-step tick: a raw ping-pong of lock-step samples between two
# processes on this host (see pingpong.cpp). Inside a private namespace:
#   scripts/isolated bench/pingpong.sh [round-trips] [build-dir]
# Prints the round trip back to back (a lock-step trial's floor) and at 160 Hz (the real-time
# loop's floor: both sides wake from idle for every sample).
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-3000}
bin=${2:-build-release}/bin
[[ ${TAUGAIT_ISOLATED:-} == 1 ]] || { echo "run me inside scripts/isolated"; exit 2; }
"$bin/bench_pingpong" echo & echo_pid=$!
trap 'kill $echo_pid 2>/dev/null || true' EXIT
"$bin/bench_pingpong" ping "$n"
"$bin/bench_pingpong" ping "$((n / 2))" 160
