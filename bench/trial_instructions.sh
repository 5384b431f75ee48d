#!/usr/bin/env bash
# Instructions per simulated trial, counted by callgrind: the same number on every run of the
# same binary, whatever else the machine does (wall-clock medians on a shared VM vary by 1.5x
# over minutes). Counts one call of run_trial (the walking benchmark's first trial), leaving out
# settled_robot (where a process settles once; with a binary that settles in every trial, as the
# baseline did, the settling is inside run_trial and counted).
#   bench/trial_instructions.sh [BENCH_SIM] [SUBSTEPS/ITERATIONS ...]   (default build-release, 3/10)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build-release/bin/bench_sim}
shift || true
[ $# -gt 0 ] || set -- 3/10
for setting in "$@"; do
  out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null \
    "--toggle-collect=taugait::sim::run_trial*" "--toggle-collect=taugait::sim::settled_robot*" \
    "$bin" --benchmark_filter="walking/$setting\$" --benchmark_min_time=0.2 2>&1)
  echo "$setting: $(grep -oP 'Collected : \K[0-9]+' <<<"$out") instructions ($bin)"
done
