#!/usr/bin/env bash
# check_units.sh TAUGAIT SOURCE_DIR
# deploy/systemd's units pass `systemd-analyze verify` with no warning (unknown keys, bad values
# and missing binaries are all reported), with the worker's ExecStart pointed at this build's
# binary; and the check itself fails on a unit with an unknown key. (No systemd runs here: the
# units are verified, not started.)
set -euo pipefail
[[ $# -eq 2 ]] || { echo "usage: check_units.sh TAUGAIT SOURCE_DIR" >&2; exit 2; }
taugait=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
verify() {  # prints and fails on any message
  local out
  out=$(cd "$tmp" && systemd-analyze verify --man=no "$@" 2>&1) || { echo "$out"; return 1; }
  [[ -z $out ]] || { echo "$out"; return 1; }
}
for u in "$src"/deploy/systemd/*.service; do
  sed "s#/usr/local/bin/taugait#$taugait#" "$u" >"$tmp/$(basename "$u")"
done
verify ./taugait-discovery.service ./taugait-worker@1.service || { echo "FAIL: the units do not verify"; exit 1; }
sed 's/^Restart=always/Restrat=always/' "$tmp/taugait-worker@.service" >"$tmp/typo-worker@.service"
if verify ./typo-worker@1.service >/dev/null; then echo "FAIL: the check missed an unknown key"; exit 1; fi
echo "PASS: both units verify; a typo is caught"
