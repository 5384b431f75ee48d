#!/usr/bin/env bash
# Soak benchmark: the whole stack for a long time, looking for leaks and lost deadlines.
#   scripts/isolated bench/soak.sh [minutes=30] [build-dir=build-release]
# Runs, in one private network namespace:
#   - the emulator (a virtual AX-12A bus on a pty), `taugait sim`, and `taugait controller`
#     driving a champion genome at 160 Hz;
#   - a hot swap every minute: the bridge starts on the emulator (it takes joint_state), and is
#     stopped with SIGINT 30 s later (the simulator takes it back);
#   - beside them, an evolution (`taugait evolution`) with two workers, restarted when it ends
#     (at nice 10, as one would run it beside a robot).
# Reports each long-lived process's RSS at start and end (growth should stay <= 1 MB), the
# Fast DDS files left in /dev/shm after everything stopped, the controller's "joint states
# stopped" events outside the 3 s around a swap (deadline misses that no swap explains), and
# the evolution service's dispatch counters.
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=${1:-30}
build=${2:-build-release}
bin=$build/bin/taugait
[[ -x $bin ]] || { echo "build $bin first (cmake -DCMAKE_BUILD_TYPE=Release)"; exit 2; }
[[ ${TAUGAIT_ISOLATED:-} == 1 ]] || { echo "run me inside scripts/isolated"; exit 2; }
genome=docs/results/paper-study/tau-hyperneat-1/champion.genome.yaml
work=$(mktemp -d /tmp/taugait-soak.XXXXXX)
trap 'kill $(jobs -p) 2>/dev/null || true; wait 2>/dev/null || true' EXIT
shm_before=$(ls /dev/shm | grep -c -E '^(fastrtps_|fast_datasharing_|sem\.fastrtps_)' || true)

rss_kb() { awk '/^VmRSS:/ { print $2 }' "/proc/$1/status" 2>/dev/null || echo 0; }
# Alive and not a zombie (kill -0 succeeds on a zombie too).
alive() { local s; s=$(awk '{ print $3 }' "/proc/$1/stat" 2>/dev/null || true); [[ -n $s && $s != Z ]]; }
stamp() { date +%s.%N; }

"$bin" emulator > "$work/emulator.out" 2> "$work/emulator.log" &
emulator=$!
for _ in $(seq 100); do [[ -s $work/emulator.out ]] && break; sleep 0.1; done
port=$(head -1 "$work/emulator.out")
"$bin" sim > "$work/sim.log" 2>&1 &
sim=$!
"$bin" --log-level info controller --genome "$genome" > "$work/controller.log" 2>&1 &
controller=$!
# The evolution side at a lower priority, as a user sharing a machine with a robot would run it:
# the 160 Hz loop must not starve behind the trials.
nice -n 10 "$bin" worker --id soak-0 > "$work/worker0.log" 2>&1 &
w0=$!
nice -n 10 "$bin" worker --id soak-1 > "$work/worker1.log" 2>&1 &
w1=$!
sleep 10  # past start-up allocations: the baseline is the steady state
declare -A rss0 name
for p in emulator sim controller w0 w1; do
  pid=${!p}
  name[$pid]=$p
  rss0[$pid]=$(rss_kb "$pid")
done
# RSS once a minute, to tell a leak (growing all along) from a plateau.
pids_in_order=("$emulator" "$sim" "$controller" "$w0" "$w1")
echo "minute,emulator,sim,controller,w0,w1" > "$work/rss.csv"
sample_rss() {
  local row=$1 pid
  for pid in "${pids_in_order[@]}"; do row+=",$(rss_kb "$pid")"; done
  echo "$row" >> "$work/rss.csv"
}
sample_rss 0

runs=0
evolve() {
  runs=$((runs + 1))
  nice -n 10 "$bin" evolution --out "$work/run-$runs" --seed "$runs" --population 20 --generations 20 --no-plot \
    > "$work/evolution-$runs.log" 2>&1 &
  evolution=$!
}
evolve
swaps=()
bridge_failures=0
start=$(stamp)
end=$(echo "$start + $minutes * 60" | bc)
echo "soak: $minutes min in $work (hot swap every minute; evolution runs of 20 x 20 beside it)"
while (($(echo "$(stamp) < $end" | bc))); do
  swaps+=("$(stamp)")
  blog=$work/bridge-${#swaps[@]}.log
  "$bin" bridge --port "$port" > "$blog" 2>&1 &
  bridge=$!
  for _ in $(seq 30); do
    alive "$evolution" || { wait "$evolution" || true; evolve; }
    sleep 1
  done
  swaps+=("$(stamp)")
  if kill -INT "$bridge" 2>/dev/null; then
    wait "$bridge" || echo "$(basename "$blog" .log) exited with $? after SIGINT"
  else
    wait "$bridge" || true
    bridge_failures=$((bridge_failures + 1))
    echo "$(basename "$blog" .log) had stopped by itself: $(tail -1 "$blog")"
  fi
  for _ in $(seq 30); do
    alive "$evolution" || { wait "$evolution" || true; evolve; }
    sleep 1
  done
  sample_rss "$(echo "($(stamp) - $start) / 60" | bc)"
  printf '\r%d/%d min, %d swaps, %d evolution runs' "$(echo "($(stamp) - $start) / 60" | bc)" "$minutes" \
    "${#swaps[@]}" "$runs"
done
echo
printf "%-12s %12s %12s %12s\n" process "RSS start kB" "RSS end kB" "growth kB"
worst=0
for pid in "${!rss0[@]}"; do
  now=$(rss_kb "$pid")
  growth=$((now - rss0[$pid]))
  ((growth > worst)) && worst=$growth
  printf "%-12s %12d %12d %12d\n" "${name[$pid]}" "${rss0[$pid]}" "$now" "$growth"
done
kill -INT "$controller" "$w0" "$w1" "$sim" 2>/dev/null || true
kill -INT "$evolution" 2>/dev/null || true
wait "$controller" "$w0" "$w1" "$sim" "$evolution" 2>/dev/null || true
kill -INT "$emulator" 2>/dev/null || true
wait "$emulator" 2>/dev/null || true
sleep 1
shm_after=$(ls /dev/shm | grep -c -E '^(fastrtps_|fast_datasharing_|sem\.fastrtps_)' || true)

# Deadline events in the controller's log outside +-3 s of a swap (log times are local clock).
python3 - "$work/controller.log" "${swaps[@]}" <<'EOF'
import datetime, re, sys
log, swaps = sys.argv[1], [float(s) for s in sys.argv[2:]]
day = datetime.date.today()
events = []
for line in open(log, errors="replace"):
    m = re.match(r"\[(\d\d):(\d\d):(\d\d)\.(\d+)\]", line)
    if m and "joint states stopped" in line:
        t = datetime.datetime.combine(day, datetime.time(*map(int, m.groups()[:3]), int(m.group(4)) * 1000)).timestamp()
        events.append(t)
outside = [t for t in events if all(abs(t - s) > 3 for s in swaps)]
print(f"controller: {len(events)} 'joint states stopped' events, {len(outside)} of them outside the 3 s around a swap ({len(swaps)} swaps)")
EOF
echo "evolution runs: $runs; dispatch counters of the last finished one:"
for ((r = runs; r >= 1; --r)); do
  if grep -q "finished run" "$work/evolution-$r.log"; then grep -o "dispatch:.*" "$work/evolution-$r.log"; break; fi
done
echo "RSS per minute (kB): $work/rss.csv; growth in the first and the second half:"
python3 - "$work/rss.csv" <<'EOF'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
head, data = rows[0], [list(map(int, r)) for r in rows[1:]]
mid = data[len(data) // 2]
for i, name in enumerate(head[1:], 1):
    print(f"  {name:10s} {mid[i] - data[0][i]:6d} kB then {data[-1][i] - mid[i]:6d} kB")
EOF
echo "Fast DDS files in /dev/shm: $shm_before before, $shm_after after (all processes stopped)"
echo "bridges that stopped by themselves before their swap: $bridge_failures of $(( ${#swaps[@]} / 2 ))"
echo "largest RSS growth: $worst kB; logs in $work"
