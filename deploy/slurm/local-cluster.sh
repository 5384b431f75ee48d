#!/usr/bin/env bash
# A one-node Slurm cluster of this machine's own, for tests and for trying the sbatch script:
# munged, slurmctld and slurmd from Debian's packages, every file under DIR, every address
# 127.0.0.1. Nothing under /etc or /run is touched.
#
#   local-cluster.sh start DIR [CPUS]   writes DIR/slurm.conf, starts the three daemons and waits
#                                       until the node is idle; prints the environment to source
#   local-cluster.sh stop DIR           stops them (SIGTERM, then SIGKILL after 10 s)
#
# Clients find the cluster through SLURM_CONF=DIR/slurm.conf (the start command prints it).
set -euo pipefail

usage() { echo "usage: $0 start DIR [CPUS] | stop DIR" >&2; exit 2; }
[[ $# -ge 2 ]] || usage
cmd=$1
dir=$(realpath -m "$2")
cpus=${3:-$(nproc)}

stop() {
  local pids=()
  for f in slurmd slurmctld munged; do
    [[ -s $dir/$f.pid ]] && pids+=("$(cat "$dir/$f.pid")")
  done
  [[ ${#pids[@]} -gt 0 ]] || return 0
  kill -TERM "${pids[@]}" 2>/dev/null || true
  for _ in $(seq 100); do
    kill -0 "${pids[@]}" 2>/dev/null || { rm -f "$dir"/*.pid; return 0; }
    sleep 0.1
  done
  kill -KILL "${pids[@]}" 2>/dev/null || true
  rm -f "$dir"/*.pid
}

free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

case $cmd in
stop) stop; exit 0 ;;
start) ;;
*) usage ;;
esac

for b in munged slurmctld slurmd sinfo; do
  command -v "$b" >/dev/null || { echo "$0: $b is not installed (apt-get install munge slurmctld slurmd slurm-client)" >&2; exit 1; }
done
[[ $cpus =~ ^[1-9][0-9]*$ ]] || { echo "$0: CPUS must be a positive integer, not '$cpus'" >&2; exit 2; }
mkdir -p "$dir"/{munge,state,spool,log}
chmod 755 "$dir/munge"  # clients must reach the socket; the key itself is 0400
node=$(hostname -s)
# Slurm binds with getaddrinfo(AI_ADDRCONFIG), which finds nothing when only loopback is up, as
# in a private network namespace: such a namespace gets a veth pair of its own with an address on
# one end (the pair links the namespace to itself and reaches nothing; every Slurm address stays
# 127.0.0.1).
if ! ip -o addr show scope global | grep -q inet; then
  ip link add tgslurm0 type veth peer name tgslurm1
  ip addr add 10.254.254.1/30 dev tgslurm0
  ip link set tgslurm0 up
  ip link set tgslurm1 up
fi
getent hosts "$node" | grep -q '^127\.' || {
  echo "$0: this host's name '$node' does not resolve to a loopback address (add it to /etc/hosts)" >&2
  exit 1
}

# munge: a key of this cluster's own, its socket in DIR.
[[ -f $dir/munge/munge.key ]] || { head -c 1024 /dev/urandom >"$dir/munge/munge.key"; chmod 400 "$dir/munge/munge.key"; }
munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed"

ctld_port=$(free_port)
slurmd_port=$(free_port)
cat >"$dir/slurm.conf" <<CONF
# Written by local-cluster.sh: a one-node cluster on 127.0.0.1.
ClusterName=taugait-local
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
KillWait=10
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF

export SLURM_CONF=$dir/slurm.conf
slurmctld -i -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N "$node"
for _ in $(seq 300); do
  if sinfo -h -o '%t' 2>/dev/null | grep -qx 'idle'; then
    echo "export SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.1
done
echo "$0: the node did not become idle in 30 s; logs in $dir/log" >&2
stop
exit 1
