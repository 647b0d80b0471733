#!/usr/bin/env bash
# Set-up, build and the whole test suite (CTest), in the `dev` preset.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
cmake --preset dev
cmake --build --preset dev
ctest --preset dev
