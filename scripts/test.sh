#!/usr/bin/env bash
# Set-up, then the whole test suite four ways, and the lint:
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

scripts/setup.sh
cmake --preset dev
cmake --build --preset dev
ctest --preset dev
scripts/lint.sh

cmake --preset minimal
cmake --build --preset minimal
ctest --preset minimal

cmake --preset asan
cmake --build --preset asan
ctest --preset asan

scripts/fuzz.sh "${WMR_TEST_FUZZ_RUNS:-50000}"
