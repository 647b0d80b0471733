#!/usr/bin/env bash
# Set-up, Release build, and the demo: the paper's mixed trajectory (Fig. 6).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
build/release/src/wmr run scenarios/mixed.yaml --out renders/mixed
echo
echo "Logs:       renders/mixed/kinematic.csv, renders/mixed/bullet.csv  (one row per controller step)"
echo "Comparison: renders/mixed/comparison.csv  (gap between the two plants)"
echo "Summary:    renders/mixed/summary.json"
