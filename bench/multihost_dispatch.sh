#!/usr/bin/env bash
# Real workers on namespace hosts, a study on the first host: dispatch efficiency, the time to
# match every worker, and results equal to a 1-worker study's; then the same study with a
# quarter of the workers killed and restarted mid-run. Inside a private namespace:
#   scripts/isolated bench/multihost_dispatch.sh [build-dir] [profiles...]
# Default: build-release, profiles discovery-server and lan. Sizes come from the environment:
#   HOSTS=8 PER_HOST=4 GENERATIONS=20 POPULATION=100 RUNS=2 (per method; 2 methods)
#   PARALLEL=4 (runs at once: a run's generation tail is another run's work) TRIAL=2.0 (s; the frequency window starts at 1 s)
# The hosts are tests/multihost/with_hosts.sh's: network namespaces on one bridge, 10.77.0.k.
# Every number comes from the runs' dispatch.yaml (bench/multihost_dispatch.py reads them):
#   efficiency = sum of workers' reported busy seconds / (workers x the study's evaluating span),
#   the span running from the first generation's start to the last one's end over all runs.
# The work directory (WORK, default build/bench-multihost) keeps every study and log.
set -euo pipefail
cd "$(dirname "$0")/.."
[[ ${TAUGAIT_ISOLATED:-} == 1 ]] || { echo "run me inside scripts/isolated" >&2; exit 2; }
if [[ ${TAUGAIT_MULTIHOST:-} != 1 ]]; then
  exec tests/multihost/with_hosts.sh "${HOSTS:-8}" "$0" "$@"
fi
build=$(realpath "${1:-build-release}")
bin=$build/bin/taugait
profiles=("${@:2}")
[[ ${#profiles[@]} -gt 0 ]] || profiles=(discovery-server lan)
per_host=${PER_HOST:-4}
read -r -a hosts <<< "$TAUGAIT_HOSTS"
workers=$((${#hosts[@]} * per_host))
work=$(realpath -m "${WORK:-build/bench-multihost}")
rm -rf "$work"
mkdir -p "$work"
cat > "$work/experiment.yaml" << EOF
description: dispatch benchmark (short trials)
methods: [hyperneat, tau-hyperneat]
runs: ${RUNS:-2}
generations: ${GENERATIONS:-20}
population: ${POPULATION:-100}
seed: 1
primary_endpoint: last20_mean
neat: paper.yaml
overrides:
  trial:
    duration: ${TRIAL:-2.0}
EOF
say() { echo "multihost_dispatch: $*" >&2; }
# Run on host H. In the background as `ip netns exec` itself (it execs the command, so $! is the
# program's pid), never through a shell function, whose subshell a signal would stop instead.

pids=()
stop_workers() {
  kill -TERM "${pids[@]}" 2> /dev/null || true
  for p in "${pids[@]}"; do wait "$p" 2> /dev/null || true; done
  pids=()
}
trap stop_workers EXIT

# worker ID HOST PROFILE: one worker in the background, its log in $work/logs.
declare -A worker_pid
start_worker() {
  ip netns exec "$2" "$bin" --dds-profile "$3" worker --id "$1" > "$work/logs/$1.log" 2>&1 &
  pids+=($!)
  worker_pid[$1]=$!
}

study() {  # study NAME PROFILE [--kill]: the study on host 1 with every worker on the hosts
  local name=$1 profile=$2 kill=${3:-} dir=$work/$1
  mkdir -p "$work/logs"
  if [[ $profile == discovery-server ]]; then
    ip netns exec "${hosts[0]}" fastdds discovery -i 0 -l 10.77.0.1 -p 11811 > "$work/logs/discovery-$name.log" 2>&1 &
    pids+=($!)
    export TAUGAIT_DISCOVERY_SERVER=10.77.0.1:11811
  fi
  for h in "${hosts[@]}"; do
    for j in $(seq 1 "$per_host"); do start_worker "$h-w$j-$name" "$h" "$profile"; done
  done
  local t0 status
  t0=$(date +%s.%N)
  ip netns exec "${hosts[0]}" "$bin" --dds-profile "$profile" experiment run "$work/experiment.yaml" --out "$dir" \
    --workers 0 --parallel-runs "${PARALLEL:-4}" > "$work/logs/study-$name.log" 2>&1 &
  local study_pid=$!
  if [[ $kill == --kill ]]; then
    # A quarter of the workers (worker 1 of every host), SIGKILLed once the first run is at
    # generation 5, then started again under new ids, as a restarted machine would be.
    until grep -qs '^5,' "$dir"/*-1/generations.csv; do
      kill -0 $study_pid 2> /dev/null || break
      sleep 0.2
    done
    for h in "${hosts[@]}"; do kill -KILL "${worker_pid[$h-w1-$name]}"; done
    say "$name: killed worker 1 of every host (${#hosts[@]} of $workers) at generation 5 of run 1"
    sleep 2
    for h in "${hosts[@]}"; do start_worker "$h-w1-$name-again" "$h" "$profile"; done
  fi
  set +e
  wait $study_pid
  status=$?
  set -e
  awk -v a="$(date +%s.%N)" -v b="$t0" 'BEGIN { printf "%.3f\n", a - b }' > "$dir.wall"
  stop_workers
  unset TAUGAIT_DISCOVERY_SERVER
  # A worker left over would serve, and skew, the next study.
  if pgrep -f "$bin --dds-profile .* worker " > /dev/null; then
    say "workers of study $name outlived it: $(pgrep -af "$bin --dds-profile .* worker " | head -3)"
    exit 1
  fi
  [[ $status == 0 ]] || { say "study $name exited $status (see $work/logs/study-$name.log)"; exit 1; }
}

say "$workers workers on ${#hosts[@]} hosts; the 1-worker reference study first"
mkdir -p "$work/logs"
ip netns exec "${hosts[0]}" "$bin" --dds-profile lan experiment run "$work/experiment.yaml" --out "$work/reference" \
  --workers 1 --parallel-runs 1 > "$work/logs/study-reference.log" 2>&1
names=("reference:1:1")
for profile in "${profiles[@]}"; do
  say "profile $profile"
  study "$profile" "$profile"
  names+=("$profile:$workers:$workers")
done
say "profile ${profiles[-1]}, a quarter of the workers killed and restarted"
study "${profiles[-1]}-kill" "${profiles[-1]}" --kill
names+=("${profiles[-1]}-kill:$((workers + ${#hosts[@]})):$workers")
python3 bench/multihost_dispatch.py "$work" "${names[@]}" | tee "$work/summary.txt"
