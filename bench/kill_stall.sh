#!/usr/bin/env bash
# Whether a participant killed mid-write can stall other writers' samples on this host: the
# simulator's joint_state, watched while a flooding second writer is SIGKILLed, CYCLES times,
# once per DDS profile (bench/kill_stall.py says how). Inside a private namespace:
#   scripts/isolated bench/kill_stall.sh [cycles] [build-dir] [profiles...]
# Default profiles: loopback (shared memory for data) and loopback-udp (no shared memory).
set -euo pipefail
cd "$(dirname "$0")/.."
cycles=${1:-120}
bin=${2:-build-release}/bin
profiles=("${@:3}")
[[ ${#profiles[@]} -gt 0 ]] || profiles=(loopback loopback-udp)
[[ ${TAUGAIT_ISOLATED:-} == 1 ]] || { echo "run me inside scripts/isolated"; exit 2; }
for profile in "${profiles[@]}"; do
  echo "== profile $profile"
  TAUGAIT_DDS_PROFILE=$profile "$bin/taugait" sim > /dev/null 2>&1 & sim=$!
  trap 'kill $sim 2>/dev/null || true' EXIT
  sleep 2
  TAUGAIT_DDS_PROFILE=$profile python3 bench/kill_stall.py "$bin/taugait" "$cycles" | tail -1
  kill $sim; wait $sim 2>/dev/null || true
done
