#!/usr/bin/env bash
# The whole test suite: set up (install what is missing, build), then run every ctest test inside
# a private network namespace (labels unit, integration, fault, security, multihost, fuzz), then
# a bounded fuzz run of every libFuzzer target (TAUGAIT_FUZZ_SECONDS each, default 30; 0 skips).
# Extra arguments go to ctest (e.g. -L unit, -R Profiles) and skip the fuzz run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# The namespace is checked twice: scripts/isolated refuses to run without it, and every test
# that opens a participant refuses to run outside one (tests/support/dds_test_main.cpp).
scripts/isolated ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 300 "$@"
if [[ $# -eq 0 && ${TAUGAIT_FUZZ_SECONDS:-30} != 0 ]]; then
  TAUGAIT_FUZZ_SECONDS=${TAUGAIT_FUZZ_SECONDS:-30} scripts/fuzz.sh
fi
