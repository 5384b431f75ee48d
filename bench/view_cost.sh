#!/usr/bin/env bash
# What `taugait view` costs while `taugait sim` publishes 160 Hz joint_state and odometry and
# `taugait controller --hold-zero` 160 Hz joint_command: the view's CPU (user + system time over
# wall time, as % of one core, from /proc/PID/stat) for D seconds with no page open, then with one
# page open in headless Chromium (the browser's own CPU is not counted: it is the user's). Also
# the state events the view sent per second. Run inside a private network namespace:
#   scripts/isolated bench/view_cost.sh [seconds] [build-dir] [repetitions]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
bin=${2:-build-release}/bin/taugait
reps=${3:-3}
[[ -x $bin ]] || { echo "build $bin first (cmake -DCMAKE_BUILD_TYPE=Release)"; exit 2; }
[[ ${TAUGAIT_ISOLATED:-} == 1 ]] || { echo "run me inside scripts/isolated"; exit 2; }
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
ticks=$(getconf CLK_TCK)

"$bin" --log-level warn sim --no-ros-mirror > /dev/null 2>&1 &
"$bin" --log-level warn controller --hold-zero > /dev/null 2>&1 &
sleep 2
printf "%-4s %-6s %12s %14s\n" rep pages "CPU % core" "events/s sent"
for rep in $(seq "$reps"); do
for pages in 0 1; do
  "$bin" --log-level info view --port 0 > "$work/view$pages.out" 2> "$work/view$pages.err" &
  pid=$!
  until grep -q "view: http" "$work/view$pages.out"; do sleep 0.1; done
  url=$(grep -o 'http://[0-9.:]*/' "$work/view$pages.out")
  if [[ $pages -eq 1 ]]; then
    (sleep $((seconds + 8)) | node tests/view/js/page_driver.mjs "$url" 1280x720 > /dev/null 2>&1) &
    page=$!
    sleep 8  # Chromium starts and the page connects
  fi
  start=$(awk -v t="$ticks" '{ print ($14 + $15) / t }' "/proc/$pid/stat")
  sleep "$seconds"
  end=$(awk -v t="$ticks" '{ print ($14 + $15) / t }' "/proc/$pid/stat")
  kill -INT $pid
  wait $pid || true
  sent=$(grep -o '[0-9]* events sent' "$work/view$pages.err" | awk '{print $1}')
  printf "%-4s %-6s %12.2f %14.1f\n" "$rep" "$pages" "$(echo "($end - $start) * 100 / $seconds" | bc -l)" \
    "$(echo "${sent:-0} / ($seconds + 8 * $pages)" | bc -l)"
  [[ $pages -eq 0 ]] || wait $page || true
done
done
