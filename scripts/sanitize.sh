#!/usr/bin/env bash
# The test suite under a sanitizer, in its own build tree (build-asan or build-tsan):
#   scripts/sanitize.sh [address|thread] [ctest arguments...]
# or only some test executables, built and run alone (what scripts/test.sh does for the threaded
# cores under ThreadSanitizer):
#   TAUGAIT_SANITIZE_TARGETS="test_a test_b" scripts/sanitize.sh thread
# or only some executables built, then ctest with the arguments given (what scripts/test.sh does
# for the unit tests under AddressSanitizer):
#   TAUGAIT_SANITIZE_TARGETS=taugait_unit_tests scripts/sanitize.sh address -L unit
# (taugait_unit_tests is every unit-test executable, built in parallel)
# address: AddressSanitizer and UndefinedBehaviorSanitizer, aborting on the first report (leaks
# included); thread: ThreadSanitizer. Our code is instrumented, Debian's Fast DDS, Bullet and
# yaml-cpp are not (a race or overflow inside them is not seen). The Python module is left out
# (an instrumented module cannot load into an uninstrumented python3). Runs inside the private
# network namespace, like scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-address}
shift || true
case "$kind" in
  address) build=build-asan ;;
  thread) build=build-tsan ;;
  *) echo "sanitize.sh: give address or thread, not '$kind'" >&2; exit 2 ;;
esac
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTAUGAIT_SANITIZE="$kind" -DTAUGAIT_BUILD_PYTHON=OFF \
  -DTAUGAIT_BUILD_BENCH=OFF > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
targets=${TAUGAIT_SANITIZE_TARGETS:-}
if [[ -n $targets ]]; then
  # shellcheck disable=SC2086  # a list of target names
  cmake --build "$build" -j"$(nproc)" --target $targets
else
  cmake --build "$build" -j"$(nproc)"
fi
# new_delete_type_mismatch=0: Fast DDS 2.9.1 itself deletes an RTPSReader through a base of
# another size (inside RTPSReader::~RTPSReader, at every participant's deletion); leaks that
# start in Debian's libraries are suppressed (tests/sanitizers/lsan.supp).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:halt_on_error=1:new_delete_type_mismatch=0}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
if [[ -n $targets && $# -eq 0 ]]; then
  status=0
  for t in $targets; do
    echo "== $t under the $kind sanitizer"
    scripts/isolated "$build/bin/$t" --gtest_brief=1 "$@" || { status=1; echo "== $t FAILED" >&2; }
  done
  exit $status
fi
# Instrumented code is slower: every test gets twice its usual time.
exec scripts/isolated ctest --test-dir "$build" -j"$(nproc)" --timeout 600 --output-on-failure "$@"
