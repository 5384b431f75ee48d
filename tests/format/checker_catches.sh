#!/bin/bash
# The format check can fail: a copy of the project's .clang-format beside a badly laid-out file
# must be reported (exit 1, the file named), and the same file after clang-format -i must pass.
set -euo pipefail
check=$1
src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$src/.clang-format" "$dir/"
printf 'int  f( int x ){return x+1;}\n' > "$dir/bad.cpp"
if out=$(bash "$check" "$dir" 2>&1); then
  echo "FAIL: a badly formatted file passed: $out"; exit 1
fi
grep -q "not clang-formatted: ./bad.cpp" <<<"$out" || { echo "FAIL: the file is not named: $out"; exit 1; }
format=$(command -v clang-format || command -v clang-format-14)
"$format" -i --style=file "$dir/bad.cpp"
bash "$check" "$dir" > /dev/null || { echo "FAIL: the formatted file does not pass"; exit 1; }
echo "the format check names a misformatted file and passes it once formatted"
