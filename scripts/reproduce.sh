#!/usr/bin/env bash
# Set-up, Release build, and the reproduction: regenerates docs/reproduction.md and
# docs/figures/ from the current code.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
scripts/configure.sh release
cmake --build --preset release
build/release/src/wmr_reproduce "$(pwd)" "$@"
