#!/usr/bin/env bash
# The habits CI checks besides the tests: every C++ file formatted as .clang-format says, and
# every source of src/ clean under .clang-tidy (bug-prone patterns, needless copies, functions
# longer than about a screen). Needs the `dev` build's compile_commands.json: scripts/test.sh
# builds it first.
set -euo pipefail
cd "$(dirname "$0")/.."

mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp')
clang-format --dry-run --Werror "${files[@]}"
echo "lint: ${#files[@]} files formatted"

[[ -f build/dev/compile_commands.json ]] || { echo "lint: build the dev preset first" >&2; exit 1; }
# -quiet keeps the output to the findings; a finding is an error (.clang-tidy: WarningsAsErrors).
# The libraries build as unity sources (src/CMakeLists.txt), each a few files of src/ included
# into one; clang-tidy reads those, and reports what it finds in the files of src/ they hold.
run-clang-tidy -p build/dev -quiet -j "$(nproc)" -extra-arg=-Wno-unknown-warning-option \
  "^($(pwd)/src/.*\.cpp|$(pwd)/build/dev/src/.*/Unity/unity_[0-9]+_cxx\.cxx)$" \
  > build/dev/clang-tidy.log 2>&1 || {
  grep -E "(error|warning):" build/dev/clang-tidy.log | sort -u >&2
  echo "lint: clang-tidy found the problems above (whole log: build/dev/clang-tidy.log)" >&2
  exit 1
}
echo "lint: clang-tidy clean"
