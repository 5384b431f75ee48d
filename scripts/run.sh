#!/usr/bin/env bash
# The main job: set up, then run everything on this host inside a private network namespace
# (loopback profile), so nothing leaves the machine.
#
# Until the evolution service exists this runs the most complete thing there is: a joint-command
# publisher at 160 Hz, watched with `taugait topic list`, `hz` and `echo`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
exec scripts/isolated bash -c '
  set -e
  bin=build/bin/taugait
  $bin topic pub rt/taugait/joint_command "{position: [0.3, -0.3, 0.3, -0.3, 0.3, -0.3, 0.3, -0.3, 0.1], source: demo}" \
       --rate 160 --count 960 > /dev/null &
  pub=$!
  echo "== taugait topic list"; $bin topic list --wait 1
  echo "== taugait topic hz rt/taugait/joint_command"; $bin topic hz rt/taugait/joint_command --reports 2
  echo "== taugait topic echo rt/taugait/joint_command -n 1"; $bin topic echo rt/taugait/joint_command -n 1
  wait $pub
'
