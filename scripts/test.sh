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
# The cores that run threads of their own, under ThreadSanitizer (a report fails the run): the
# thread-pool evaluator, the view server, and the serial port with the servo emulator's thread
# under the bus and the servo robot. TAUGAIT_TSAN=0 skips it.
if [[ $# -eq 0 && ${TAUGAIT_TSAN:-1} != 0 ]]; then
  TAUGAIT_SANITIZE_TARGETS="test_batch_evaluator test_view_server test_ax12_bus test_servo_robot" \
    scripts/sanitize.sh thread
fi
