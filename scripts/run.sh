#!/usr/bin/env bash
# The main job: set up (install what is missing, build), then evolve a Quadratot gait with every
# participant on this host (the evolution service and one worker process per core, over DDS with
# the loopback profile), inside a private network namespace so nothing leaves the machine.
# Extra arguments go to `taugait evolve` (e.g. --method hyperneat, --paper, --seed 7).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
exec scripts/isolated build/bin/taugait evolve --generations 30 --population 60 "$@"
