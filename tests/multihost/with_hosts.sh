#!/usr/bin/env bash
# with_hosts.sh N CMD [ARGS...]
# Inside the test suite's private network namespace (it refuses to run anywhere else), builds N
# "hosts": network namespaces tgh1..tghN, each with an eth0 veth'd onto one bridge tg-br and the
# address 10.77.0.<k>/24, loopback up and multicast routed to eth0; then runs CMD with
# TAUGAIT_HOSTS="tgh1 ... tghN" and TAUGAIT_MULTIHOST=1. Processes of host k run under
# `ip netns exec tghk`. The bridge lives in a network namespace of its own (nested in the
# suite's), so tests running in parallel never see it, and a private mount namespace holds
# /run/netns: nothing outlives CMD.
set -euo pipefail
if [[ ${TAUGAIT_ISOLATED:-} != 1 ]]; then echo "with_hosts.sh: not inside scripts/isolated" >&2; exit 97; fi
others=$(awk -F: 'NR > 2 { gsub(/ /, "", $1); if ($1 != "lo") print $1 }' /proc/self/net/dev)
if [[ -n $others ]]; then echo "with_hosts.sh: interfaces besides lo: $others" >&2; exit 97; fi
n=$1
shift
exec unshare --net --mount --propagation private -- bash -c '
set -euo pipefail
n=$1; shift
ip link set lo up
mkdir -p /run/netns
mount -t tmpfs tg-netns /run/netns
ip link add tg-br type bridge
ip link set tg-br up
hosts=""
for k in $(seq 1 "$n"); do
  h=tgh$k
  ip netns add $h
  ip link add tg-v$k type veth peer name eth0 netns $h
  ip link set tg-v$k master tg-br up
  ip -n $h link set lo up
  ip -n $h addr add 10.77.0.$k/24 dev eth0
  ip -n $h link set eth0 up
  ip -n $h link set eth0 multicast on
  ip -n $h route add 224.0.0.0/4 dev eth0
  hosts="$hosts $h"
done
export TAUGAIT_HOSTS="${hosts# }" TAUGAIT_MULTIHOST=1
set +e
"$@"
status=$?
for h in $TAUGAIT_HOSTS; do ip netns pids $h | xargs -r kill -9 2>/dev/null || true; done
exit $status
' with_hosts "$n" "$@"
