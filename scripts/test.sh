#!/usr/bin/env bash
# The whole test suite: set up (install what is missing, build), then run every ctest test inside
# a private network namespace. Extra arguments go to ctest (e.g. -L unit, -R Profiles).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# The namespace is checked twice: scripts/isolated refuses to run without it, and every test
# that opens a participant refuses to run outside one (tests/support/dds_test_main.cpp).
exec scripts/isolated ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 300 "$@"
