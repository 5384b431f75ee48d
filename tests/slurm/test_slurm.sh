#!/usr/bin/env bash
# test_slurm.sh TAUGAIT SOURCE_DIR
# A study through a real Slurm (Debian's munge, slurmctld and slurmd, started by
# deploy/slurm/local-cluster.sh) with deploy/slurm/taugait-study.sbatch: submitted, cancelled
# with scancel after its first generations, submitted again, it must end with the same
# generations and champions as the same study run locally. The cluster lives in a network
# namespace nested in the suite's private one, so the interface Slurm needs (see
# local-cluster.sh) never appears in the namespace the other tests share.
set -euo pipefail
if [[ ${TAUGAIT_ISOLATED:-} != 1 ]]; then echo "test_slurm.sh: not inside scripts/isolated" >&2; exit 97; fi
[[ $# -eq 2 ]] || { echo "usage: test_slurm.sh TAUGAIT SOURCE_DIR" >&2; exit 2; }
export TAUGAIT=$1 SRC=$2
exec unshare --net -- bash -c '
set -euo pipefail
ip link set lo up
ip link set lo multicast on
ip route add 224.0.0.0/4 dev lo
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d /tmp/taugait_slurm.XXXXXX)
cluster=$tmp/cluster
trap "\"$SRC/deploy/slurm/local-cluster.sh\" stop \"$cluster\"" EXIT
study=(paper --runs 1 --generations 12 --population 8)

echo "== the study run locally"
"$TAUGAIT" experiment run "${study[@]}" --workers 2 --out "$tmp/local" 2>"$tmp/local.log" ||
  { tail -n 30 "$tmp/local.log"; fail "the local run failed"; }

echo "== a one-node Slurm cluster with 2 CPUs"
"$SRC/deploy/slurm/local-cluster.sh" start "$cluster" 2 ||
  { tail -n 20 "$cluster"/log/*; fail "the cluster did not start"; }
export SLURM_CONF=$cluster/slurm.conf
sbatch_script=$SRC/deploy/slurm/taugait-study.sbatch

echo "== submitted, then cancelled after two generations"
job=$(sbatch --parsable -n 2 -o "$tmp/job1.out" "$sbatch_script" "$tmp/slurm" "${study[@]}")
generations() { cat "$tmp"/slurm/*/generations.csv 2>/dev/null | grep -c "^[0-9]" || true; }
for _ in $(seq 1200); do [[ $(generations) -ge 2 ]] && break; sleep 0.1; done
[[ $(generations) -ge 2 ]] || { cat "$tmp/job1.out"; fail "no generation within 120 s"; }
scancel "$job"
for _ in $(seq 600); do [[ -z $(squeue -h -j "$job" 2>/dev/null) ]] && break; sleep 0.1; done
[[ -z $(squeue -h -j "$job" 2>/dev/null) ]] || fail "job $job still queued 60 s after scancel"
grep -q "begins study" "$tmp/job1.out" || { cat "$tmp/job1.out"; fail "job 1 did not begin the study"; }
done_after_cancel=$(generations)
[[ $done_after_cancel -lt 24 ]] || fail "the study finished before it was cancelled: nothing to resume"
# No taugait process of this namespace (the suite runs other tests beside this one) outlived it.
netns=$(readlink /proc/self/ns/net)
bin=$(realpath "$TAUGAIT")
for p in /proc/[0-9]*; do
  if [[ $(readlink "$p/ns/net" 2>/dev/null) == "$netns" && $(readlink "$p/exe" 2>/dev/null) == "$bin" ]]; then
    fail "a taugait process outlived the cancelled job: $(tr "\0" " " <"$p/cmdline")"
  fi
done
echo "cancelled with $done_after_cancel of 24 generations done"

echo "== submitted again: it resumes and finishes"
sbatch --wait -n 2 -o "$tmp/job2.out" "$sbatch_script" "$tmp/slurm" "${study[@]}" >/dev/null ||
  { cat "$tmp/job2.out"; fail "the resubmitted job failed"; }
grep -q "resumes the study" "$tmp/job2.out" || { cat "$tmp/job2.out"; fail "job 2 did not resume"; }
grep -q "study exited with status 0" "$tmp/job2.out" || { cat "$tmp/job2.out"; fail "job 2: the study did not end well"; }

echo "== the same result as the local run"
strip_times() { sed -E "s/,[^,]*,[^,]*$//" "$1"; }  # seconds and evaluations/s differ
for run in hyperneat-1 tau-hyperneat-1; do
  diff <(strip_times "$tmp/local/$run/generations.csv") <(strip_times "$tmp/slurm/$run/generations.csv") ||
    fail "$run: generations differ from the local run"
  cmp "$tmp/local/$run/champion.genome.yaml" "$tmp/slurm/$run/champion.genome.yaml" ||
    fail "$run: champion differs from the local run"
done
[[ -f $tmp/slurm/report.md ]] || fail "no report.md: the resumed study did not finish its analysis"
echo "PASS: cancelled after $done_after_cancel generations, resumed, equal to the local run"
"$SRC/deploy/slurm/local-cluster.sh" stop "$cluster"
trap - EXIT
rm -rf "$tmp"
'
