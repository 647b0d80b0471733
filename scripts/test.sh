#!/usr/bin/env bash
# Set-up, then the whole test suite four ways, and the lint. Each test program runs as a few
# shard processes (the `shard` label, tests/CMakeLists.txt), not a process per test:
#   1. the `dev` preset (optimised, with debug info): every test, then scripts/lint.sh
#      (clang-format and clang-tidy on the sources);
#   2. the `minimal` preset: the kinematic core alone, built without Bullet and OSMesa
#      (WMR_WITH_BULLET=OFF, WMR_WITH_FRAMES=OFF); the tests of those parts skip, saying so;
#   3. the `asan` preset: every test again under AddressSanitizer and UndefinedBehaviorSanitizer
#      (any report fails the run; tests/lsan.supp names the third-party leaks it ignores);
#   4. the libFuzzer targets (`fuzz` preset, clang), each for a fixed number of inputs from
#      its seed corpus (scripts/fuzz.sh).
# WMR_TEST_FUZZ_RUNS sets the inputs per fuzz target (default 50000).
set -euo pipefail
cd "$(dirname "$0")/.."

# Each phase's wall time goes to stderr, for docs/testing.md.
phase_start=$SECONDS
phase() {
  echo "test.sh: $1 took $((SECONDS - phase_start)) s (total $SECONDS s)" >&2
  phase_start=$SECONDS
}

# The sharded runs pass with skipped tests inside them; say how many, and where the reasons are.
skips() {
  local log=build/$1/Testing/Temporary/LastTest.log count
  count=$(grep -Eo '^\[  SKIPPED \] [A-Za-z0-9_/]+\.[A-Za-z0-9_/]+ \(' "$log" | sort -u | wc -l)
  echo "test.sh: $1: $count tests skipped (why: $log)" >&2
}

# A preset whose compiler differs from the one a build folder was made with makes CMake drop
# the folder's cache and configure again without the preset's other variables: the second
# configure puts them back.
configure() {
  cmake --preset "$1" >/dev/null
  cmake --preset "$1"
}

scripts/setup.sh
phase setup
configure dev
cmake --build --preset dev
phase "dev build"
ctest --preset dev-sharded
skips dev
phase "dev tests"
scripts/lint.sh
phase lint

configure minimal
cmake --build --preset minimal
phase "minimal build"
ctest --preset minimal
skips minimal
phase "minimal tests"

configure asan
cmake --build --preset asan
phase "asan build"
ctest --preset asan
skips asan
phase "asan tests"

scripts/fuzz.sh "${WMR_TEST_FUZZ_RUNS:-50000}"
phase fuzz
