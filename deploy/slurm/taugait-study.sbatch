#!/usr/bin/env bash
# A taugait study as a Slurm job: one worker per allocated core on every node, the study's
# evolution services on the first node, DDS discovery through a `fastdds discovery` server there.
#
#   sbatch -n CORES [-N NODES] deploy/slurm/taugait-study.sbatch STUDY_DIR [EXPERIMENT [OPTIONS...]]
#
# STUDY_DIR must be on a file system every node sees (only the first node writes to it).
# - STUDY_DIR holds no study yet: begins EXPERIMENT (a name from configs/experiments/ or a file)
#   into it, with OPTIONS passed on to `taugait experiment run` (e.g. --runs 5 --seed 1).
# - STUDY_DIR holds a study: resumes it (EXPERIMENT and OPTIONS are then ignored, except
#   --generations and --allow-other-binary). So a job that was cancelled, or ran out of time, is
#   continued by submitting the same command again; a finished study is left as it is.
#
# When the job ends, is cancelled (scancel) or reaches its time limit, Slurm sends SIGTERM: the
# study stops cleanly after its last finished generation, then the workers and the discovery
# server are stopped. Give time limits some slack over KillWait (default 30 s).
#
# Environment (sbatch exports the submitting shell's by default):
#   TAUGAIT                   the taugait binary [default: taugait on PATH]
#   TAUGAIT_DISCOVERY_PORT    the discovery server's UDP port [default: 11811]
#   TAUGAIT_DISCOVERY_IP      its address [default: the first node's, from getent hosts]
#   TAUGAIT_DOMAIN, TAUGAIT_SECURITY_DIR, ...: as for any taugait participant
#
#SBATCH --job-name=taugait-study
#SBATCH --cpus-per-task=1
#SBATCH --signal=B:TERM@60
#SBATCH --open-mode=append
set -euo pipefail

say() { echo "taugait-study: $*" >&2; }
if [[ $# -lt 1 ]]; then
  say "usage: sbatch -n CORES deploy/slurm/taugait-study.sbatch STUDY_DIR [EXPERIMENT [OPTIONS...]]"
  exit 2
fi
if [[ -z ${SLURM_JOB_ID:-} ]]; then
  say "not inside a Slurm job: submit this script with sbatch"
  exit 2
fi
study_dir=$1
shift
taugait=${TAUGAIT:-$(command -v taugait || true)}
if [[ -z $taugait || ! -x $taugait ]]; then
  say "no taugait binary: put it on PATH or set TAUGAIT (now '${TAUGAIT:-}')"
  exit 2
fi

first=$(scontrol show hostnames "$SLURM_JOB_NODELIST" | head -n 1)
ip=${TAUGAIT_DISCOVERY_IP:-$(getent ahostsv4 "$first" | awk 'NR == 1 { print $1 }')}
port=${TAUGAIT_DISCOVERY_PORT:-11811}
if [[ -z $ip ]]; then
  say "cannot find the address of node '$first': set TAUGAIT_DISCOVERY_IP"
  exit 2
fi
export TAUGAIT_DDS_PROFILE=discovery-server TAUGAIT_DISCOVERY_SERVER=$ip:$port

if [[ -f $study_dir/study.yaml ]]; then
  run=(experiment run --resume "$study_dir" --workers 0)
  # Of the options, only these apply to a resume.
  while [[ $# -gt 0 ]]; do
    case $1 in
    --generations) run+=("$1" "$2"); shift 2 ;;
    --allow-other-binary) run+=("$1"); shift ;;
    *) shift ;;
    esac
  done
  say "job $SLURM_JOB_ID resumes the study in $study_dir"
else
  if [[ $# -lt 1 ]]; then
    say "'$study_dir' holds no study: name the experiment to begin"
    exit 2
  fi
  run=(experiment run "$@" --out "$study_dir" --workers 0)
  say "job $SLURM_JOB_ID begins study '$1' in $study_dir"
fi

pids=()
stopping=0
stop_all() {
  # The study first (it finishes cleanly on SIGTERM), then the workers, then discovery.
  [[ $stopping == 1 ]] && return
  stopping=1
  [[ -n ${study_pid:-} ]] && kill -TERM "$study_pid" 2>/dev/null && wait "$study_pid" 2>/dev/null || true
  # The workers' step (the job's first) hears SIGTERM in every task and ends cleanly; a signal to
  # srun itself would make it kill them.
  scancel --signal=TERM "$SLURM_JOB_ID.0" 2>/dev/null || true
  for _ in $(seq 150); do kill -0 "$srun_pid" 2>/dev/null || break; sleep 0.1; done
  kill -TERM "${pids[@]}" 2>/dev/null || true
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
}
trap 'say "stopping (signal)"; stop_all; exit 143' TERM INT
trap stop_all EXIT

fastdds discovery -i 0 -l "$ip" -p "$port" &
pids+=($!)
# One worker per task (one task per core: --cpus-per-task=1). --overlap lets the workers share
# the first node with the study's services, which take little CPU.
srun --overlap --kill-on-bad-exit=0 --cpus-per-task=1 "$taugait" worker &
srun_pid=$!
pids+=("$srun_pid")

# In a process group of its own, so that only stop_all signals it when the time limit's warning
# reaches the batch shell alone. On scancel, Slurm signals every process of the job and stop_all
# signals the study again: taugait takes a second SIGTERM within a second for the same request
# (a later one would make it quit at once), so the study still stops cleanly and waits for its
# evolution services.
setsid "$taugait" "${run[@]}" &
study_pid=$!
set +e
wait "$study_pid"
status=$?
set -e
study_pid=
say "study exited with status $status"
stop_all
exit "$status"
