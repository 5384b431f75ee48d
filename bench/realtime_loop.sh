#!/usr/bin/env bash
# 160 Hz controller <-> simulator loop over DDS on this host; inside a private namespace:
#   scripts/isolated bench/realtime_loop.sh [samples] [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
samples=${1:-1600}
bin=${2:-build-release}/bin
[[ ${TAUGAIT_ISOLATED:-} == 1 ]] || { echo "run me inside scripts/isolated"; exit 2; }
"$bin/taugait" --log-level warn sim --clock lockstep & sim=$!
trap 'kill $sim 2>/dev/null || true' EXIT
"$bin/bench_realtime_loop" "$samples"
