#!/usr/bin/env bash
# clang-tidy with .clang-tidy (bugprone, concurrency, performance, readability-function-size) over
# taugait's own sources, tests and benchmarks aside, from build/compile_commands.json (build it
# first: scripts/setup.sh). A finding of an enforced check (WarningsAsErrors) fails; the report
# is build/tidy.log.   scripts/tidy.sh [regex of the files to check]
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ! -f build/compile_commands.json ]]; then
  echo "tidy.sh: build/compile_commands.json is missing: run scripts/setup.sh first" >&2
  exit 2
fi
tidy=$(command -v run-clang-tidy || command -v run-clang-tidy-14) || {
  echo "tidy.sh: run-clang-tidy is not installed (apt-get install clang-tidy)" >&2
  exit 2
}
files=${1:-"^$PWD/(common|evolution|sim|hardware|libs|services)/.*\\.cpp\$"}
# -Wno-unknown-warning-option: the compile commands are GCC's (-Wno-restrict is GCC's alone).
# -Wno-conversion: clang's -Wconversion also means -Wsign-conversion; GCC's build enforces its own.
status=0
"$tidy" -p build -j"$(nproc)" -quiet -extra-arg=-Wno-unknown-warning-option -extra-arg=-Wno-conversion "$files" 2>&1 |
  sed 's/\x1b\[[0-9;]*m//g' > build/tidy.log || status=$?
# One line a finding, once each (a header's finding repeats in every file that includes it).
grep -E '(warning|error): .*\[[a-z.,-]+\]$' build/tidy.log | sed "s#^$PWD/##" | sort -u || true
checked=$(grep -c '^clang-tidy' build/tidy.log || true)
if [[ $status -ne 0 ]]; then
  echo "tidy.sh: findings above fail the check ($checked files checked; the whole report: build/tidy.log)" >&2
  exit 1
fi
echo "tidy.sh: $checked files checked, no finding of an enforced check"
