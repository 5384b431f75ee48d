#!/bin/bash
# The project's .clang-tidy fails code that its enforced checks exist for: a copy of it beside a
# file with a finding of each enforced family (bugprone, concurrency, performance) must fail with
# each named, and the file fixed must pass. A function of over 100 lines fails too.
set -euo pipefail
src=$1
tidy=$(command -v clang-tidy || command -v clang-tidy-14)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$src/.clang-tidy" "$dir/"
cat > "$dir/bad.cpp" <<'CPP'
#include <cstring>
#include <string>
#include <vector>
int rounded(double x) { return static_cast<int>(x + 0.5); }
const char* why(int e) { return std::strerror(e); }
std::size_t length(std::vector<std::string> v) { return v.size(); }
CPP
if out=$("$tidy" "$dir/bad.cpp" -- -std=c++20 2>&1); then
  echo "FAIL: code with findings passed: $out"; exit 1
fi
for check in bugprone-incorrect-roundings concurrency-mt-unsafe performance-unnecessary-value-param; do
  grep -q "\[$check,-warnings-as-errors\]" <<<"$out" || { echo "FAIL: $check is not enforced: $out"; exit 1; }
done
{
  printf '#include <cmath>\n#include <string>\n#include <system_error>\n#include <vector>\n'
  printf 'long rounded(double x) { return std::lround(x); }\n'
  printf 'std::string why(int e) { return std::generic_category().message(e); }\n'
  printf 'std::size_t length(const std::vector<std::string>& v) { return v.size(); }\n'
  printf 'int short_enough(int x) {\n'  # 100 lines, braces included: at the limit
  for i in $(seq 1 97); do printf '  x += %d;\n' "$i"; done
  printf '  return x;\n}\n'
} > "$dir/good.cpp"
out=$("$tidy" "$dir/good.cpp" -- -std=c++20 2>&1) || { echo "FAIL: the fixed file does not pass: $out"; exit 1; }
{
  cat "$dir/good.cpp"
  printf 'int long_one(int x) {\n'
  for i in $(seq 1 110); do printf '  x += %d;\n' "$i"; done
  printf '  return x;\n}\n'
} > "$dir/long.cpp"
if out=$("$tidy" "$dir/long.cpp" -- -std=c++20 2>&1); then
  echo "FAIL: a function of 113 lines passed: $out"; exit 1
fi
grep -q "\[readability-function-size,-warnings-as-errors\]" <<<"$out" ||
  { echo "FAIL: the long function is not what failed: $out"; exit 1; }
echo "the tidy configuration fails each enforced family's finding and a function of over 100 lines"
