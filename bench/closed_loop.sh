#!/usr/bin/env bash
# Whole-program benchmark of the closed loop: evaluations per second of the same evolution
# (same seed and budget, so the same genomes) scored (a) in-process by one thread, (b) by one DDS
# worker process, (c) by two DDS worker processes; and the ratios. Run inside a private network
# namespace:  scripts/isolated bench/closed_loop.sh [generations] [population] [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
gens=${1:-5}
pop=${2:-60}
bin=${3:-build-release}/bin/taugait
[[ -x $bin ]] || { echo "build $bin first (cmake -DCMAKE_BUILD_TYPE=Release)"; exit 2; }
[[ ${TAUGAIT_ISOLATED:-} == 1 ]] || { echo "run me inside scripts/isolated"; exit 2; }
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT

# Trials per second over the whole run (sum of evaluation seconds from generations.csv).
rate() { awk -F, 'NR > 1 { n += $19; s += $20 } END { printf "%.2f", n / s }' "$1/generations.csv"; }
wall() { local t0=$(date +%s.%N); "$@" > /dev/null 2>&1; echo "$(date +%s.%N) - $t0" | bc; }

common=(--seed 3 --generations "$gens" --population "$pop" --no-plot)
t_serial=$(wall "$bin" evolution --local --threads 1 --out "$work/serial" "${common[@]}")
for n in 1 2; do
  pids=()
  for ((w = 0; w < n; ++w)); do "$bin" worker --id "bench-$n-$w" > /dev/null 2>&1 & pids+=($!); done
  eval "t_w$n=\$(wall \"$bin\" evolution --out \"$work/w$n\" \"\${common[@]}\")"
  kill "${pids[@]}"; wait "${pids[@]}" 2>/dev/null || true
done
same=$(for d in w1 w2; do diff <(cut -d, -f1-19 "$work/serial/generations.csv") <(cut -d, -f1-19 "$work/$d/generations.csv") > /dev/null && echo yes || echo NO; done | tr '\n' ' ')
r_s=$(rate "$work/serial"); r_1=$(rate "$work/w1"); r_2=$(rate "$work/w2")
echo "budget: $gens generations x $pop genomes = $((gens * pop)) trials (same seed: same genomes)"
printf "%-28s %10s %14s\n" path "trials/s" "wall s (all)"
printf "%-28s %10s %14.1f\n" "in-process, 1 thread" "$r_s" "$t_serial"
printf "%-28s %10s %14.1f\n" "1 DDS worker" "$r_1" "$t_w1"
printf "%-28s %10s %14.1f\n" "2 DDS workers" "$r_2" "$t_w2"
echo "DDS dispatch overhead per evaluation (1 worker vs in-process): $(echo "scale=4; (1 - $r_1 / $r_s) * 100" | bc) % (negative: the worker was faster)"
echo "2 workers / 1 worker: $(echo "scale=4; $r_2 / $r_1" | bc)x"
echo "statistics identical to the in-process run (1 worker, 2 workers): $same"
