#!/usr/bin/env bash
# Builds wmr with one object a file (WMR_UNITY_BUILD=OFF), unoptimised, into build/includes/:
# every other build joins the sources of src/ into unity sources of eight files, where a file
# that lacks an include can borrow it from the file before it. Not part of scripts/test.sh,
# for time (the kinematic core alone took 73 s on 2 cores, every part takes longer); run it
# after adding or moving includes.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build/includes -G Ninja -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_FLAGS=-O0 -DWMR_WERROR=ON \
  -DWMR_UNITY_BUILD=OFF -DWMR_BUILD_TESTS=OFF -DWMR_BUILD_BENCH=OFF >/dev/null
cmake --build build/includes -j "$(nproc)"
echo "check-includes: every source of src/ builds on its own includes"
