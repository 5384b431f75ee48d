#!/usr/bin/env bash
# What a recording costs: `taugait record` of rt/taugait/joint_state, odometry (160 Hz each, from
# `taugait sim`) and joint_command (160 Hz, from `taugait controller --hold-zero`), for D seconds
# with each compression. Reports the recorder's CPU (user + system time over wall time, as % of
# one core, from /proc/PID/stat), the file's bytes per second and the uncompressed/compressed
# ratio. Run inside a private network namespace:
#   scripts/isolated bench/record_cost.sh [seconds] [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
bin=${2:-build-release}/bin/taugait
[[ -x $bin ]] || { echo "build $bin first (cmake -DCMAKE_BUILD_TYPE=Release)"; exit 2; }
[[ ${TAUGAIT_ISOLATED:-} == 1 ]] || { echo "run me inside scripts/isolated"; exit 2; }
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
ticks=$(getconf CLK_TCK)

"$bin" --log-level warn sim > /dev/null 2>&1 &
"$bin" --log-level warn controller --hold-zero > /dev/null 2>&1 &
sleep 2
printf "%-6s %10s %12s %10s %14s\n" compr "messages" "CPU % core" "kB/s" "uncompressed/x"
for c in none zstd lz4; do
  "$bin" --log-level warn record rt/taugait/joint_state rt/taugait/odometry rt/taugait/joint_command \
    -o "$work/$c.mcap" --compression "$c" > "$work/$c.out" &
  pid=$!
  sleep "$seconds"
  # utime and stime (fields 14, 15 of /proc/PID/stat), read before the recorder is stopped.
  cpu=$(awk -v t="$ticks" '{ print ($14 + $15) / t }' "/proc/$pid/stat")
  kill -INT $pid
  wait $pid
  bytes=$(stat -c %s "$work/$c.mcap")
  messages=$(grep -o 'recorded [0-9]*' "$work/$c.out" | awk '{print $2}')
  plain=$(grep -o '[0-9.]* % of uncompressed' "$work/$c.out" | awk '{print $1}')
  printf "%-6s %10s %12.2f %10.1f %14.2f\n" "$c" "$messages" "$(echo "$cpu * 100 / $seconds" | bc -l)" \
    "$(echo "$bytes / 1000 / $seconds" | bc -l)" "$(echo "100 / $plain" | bc -l)"
done
