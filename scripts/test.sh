#!/usr/bin/env bash
# Set-up, then the whole test suite four ways, and the lint. Each test program runs as a few
# shard processes (the `shard` label, tests/CMakeLists.txt), not a process per test:
#   1. the `dev` preset (optimised, with debug info): every test, then scripts/lint.sh
#      (clang-format and clang-tidy on the sources);
#   2. the `minimal` preset: the kinematic core alone, built without Bullet and OSMesa
#      (WMR_WITH_BULLET=OFF, WMR_WITH_FRAMES=OFF); the tests of those parts skip, saying so;
#   3. the `asan` preset (clang): every test again under AddressSanitizer and UndefinedBehaviorSanitizer
#      (any report fails the run; tests/lsan.supp names the third-party leaks it ignores);
#   4. the libFuzzer targets, built in the asan folder with edge coverage (the `fuzz` preset has
#      the full instrumentation, for scripts/fuzz.sh on its own), each for a fixed number of
#      inputs from its seed corpus (scripts/fuzz.sh --built).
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

scripts/setup.sh
phase setup
scripts/configure.sh dev
cmake --build --preset dev
phase "dev build"
ctest --preset dev-sharded
skips dev
phase "dev tests"
scripts/lint.sh
phase lint

scripts/configure.sh minimal
cmake --build --preset minimal
phase "minimal build"
ctest --preset minimal
skips minimal
phase "minimal tests"

scripts/configure.sh asan
cmake --build --preset asan
phase "asan build"
ctest --preset asan
skips asan
phase "asan tests"

scripts/fuzz.sh --built build/asan "${WMR_TEST_FUZZ_RUNS:-50000}"
phase fuzz
