#!/usr/bin/env bash
# A lock-step trial over DDS (controller and simulator as two processes) against the same trial
# in one process: wall time of each, over the same genome. Inside a private namespace:
#   scripts/isolated bench/lockstep_trial.sh GENOME [runs] [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
genome=$1
runs=${2:-5}
bin=${3:-build-release}/bin
[[ ${TAUGAIT_ISOLATED:-} == 1 ]] || { echo "run me inside scripts/isolated"; exit 2; }
"$bin/taugait" --log-level warn sim --clock lockstep & sim=$!
trap 'kill $sim 2>/dev/null || true' EXIT
sleep 1
total=0
for ((i = 0; i < runs; ++i)); do
  ms=$("$bin/taugait" run "$genome" --lockstep --no-sim 2>&1 | sed -n 's/.*trial wall time \([0-9.]*\) ms.*/\1/p')
  total=$(echo "$total + $ms" | bc)
done
"$bin/bench_trial" "$genome" "$runs"
echo "lock-step trial over DDS: $(echo "scale=1; $total / $runs" | bc) ms per trial (first command to last state; the same trial)"
