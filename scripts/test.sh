#!/usr/bin/env bash
# The whole test suite: set up (install what is missing, build), then run every ctest test inside
# a private network namespace (labels unit, integration, fault, security, multihost, fuzz), then
# a bounded fuzz run of every libFuzzer target (TAUGAIT_FUZZ_SECONDS each, default 30; 0 skips),
# the threaded cores under ThreadSanitizer, clang-tidy over our sources, and every unit-test
# executable under AddressSanitizer + UndefinedBehaviorSanitizer.
# Extra arguments go to ctest (e.g. -L unit, -R Profiles) and skip everything after it.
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
# clang-tidy's bugprone, concurrency and performance checks over our sources (.clang-tidy).
# TAUGAIT_TIDY=0 skips it.
if [[ $# -eq 0 && ${TAUGAIT_TIDY:-1} != 0 ]]; then
  scripts/tidy.sh
fi
# Every unit-test executable (the byte-level decoders, the cores with fake clocks) under ASan +
# UBSan, aborting on the first report. The integration suites under them: scripts/sanitize.sh
# address (too long for this run on 2 cores). TAUGAIT_ASAN=0 skips it.
if [[ $# -eq 0 && ${TAUGAIT_ASAN:-1} != 0 ]]; then
  # (Deploy checks the systemd units against the taugait binary, which this build leaves out.)
  TAUGAIT_SANITIZE_TARGETS=taugait_unit_tests scripts/sanitize.sh address -L unit -E '^Deploy\.'
fi
