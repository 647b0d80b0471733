#!/usr/bin/env bash
# Set-up, Release build, and the demo: the paper's mixed trajectory (Fig. 6) on every plant,
# with its frames (the physics robots solid, the ideal one as a ghost) and plots.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
scripts/configure.sh release
# Only what the run needs (wmr, its plugins and data); scripts/test.sh builds the tests.
cmake --build --preset release --target wmr_programs
build/release/src/wmr run scenarios/mixed.yaml --out renders/mixed --render
echo
echo "Logs:       renders/mixed/kinematic.csv, bullet.csv, mujoco.csv  (one row per controller step)"
echo "Comparison: renders/mixed/comparison.csv  (gap between the ideal and the Bullet robot)"
echo "Summary:    renders/mixed/summary.json"
echo "Plots:      renders/mixed/paths.png, errors.png, lag.png, gaps.png  (plots.gp drew them)"
echo "Frames:     renders/mixed/all/frame_00000.png ... frame_00800.png  (Bullet blue, MuJoCo green,"
echo "            the ideal robot a dashed purple ghost: src/plant/*/plant.cmake's COLOUR; the legend names them)"
