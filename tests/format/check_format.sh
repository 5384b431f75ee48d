#!/bin/bash
# Every C++ file of the project follows .clang-format (what `clang-format -i` would leave alone).
# Usage: check_format.sh SOURCE_DIR [FILE...]; with no FILE, every *.cpp / *.hpp outside the
# build trees and node_modules. Prints each file that differs and exits 1 if there is any.
set -euo pipefail
src=$1
shift
format=$(command -v clang-format || command -v clang-format-14 || true)
[ -n "$format" ] || { echo "check_format: clang-format is not installed (scripts/setup.sh installs it)" >&2; exit 2; }
cd "$src"
if [ $# -eq 0 ]; then
  mapfile -t files < <(find . \( -path './build*' -o -path '*/node_modules' -o -path './.git' \) -prune -o \
                             \( -name '*.cpp' -o -name '*.hpp' \) -type f -print | sort)
else
  files=("$@")
fi
[ ${#files[@]} -gt 0 ] || { echo "check_format: no C++ file under $src" >&2; exit 2; }
# One clang-format for all files (a process per file is ten times slower); each misformatted
# file appears in its warnings as "FILE:LINE:COL: error: code should be clang-formatted".
if report=$("$format" --style=file --dry-run --Werror "${files[@]}" 2>&1); then
  echo "${#files[@]} C++ files follow .clang-format"
  exit 0
fi
named=$(grep -oE '^[^:]+:[0-9]+:[0-9]+: (error|warning)' <<<"$report" | cut -d: -f1 | sort -u || true)
[ -n "$named" ] || { echo "check_format: clang-format failed: $report" >&2; exit 2; }
while read -r f; do echo "not clang-formatted: $f (run: clang-format -i $f)"; done <<<"$named"
exit 1
