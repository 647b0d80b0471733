#!/usr/bin/env bash
# Configures a CMake preset: scripts/configure.sh PRESET. A preset whose compiler differs from
# the one an existing build folder was made with makes CMake drop that folder's cache and
# configure again without the preset's other variables (build type, flags, options); a second
# configure puts them back. Every script here configures through this one.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset "$1" >/dev/null
cmake --preset "$1" >/dev/null
