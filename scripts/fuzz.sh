#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, ASan, UBSan) and runs each for a
# fixed number of inputs from its seed corpus, tests/fuzz/corpus/<target>/, with a fixed
# seed. New inputs go to a scratch folder, not into the repository. A crash leaves its input
# in the scratch folder and fails the script: copy it into tests/fuzz/regressions/<target>/
# (the replay test then runs it in every test run) and fix the bug.
#
#   scripts/fuzz.sh [RUNS]     # RUNS per target, default 20000
set -euo pipefail
cd "$(dirname "$0")/.."

runs=${1:-20000}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

scratch=$(mktemp -d "${TMPDIR:-/tmp}/wmr_fuzz.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
export LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1"
status=0
for target in scenario samples_csv urdf; do
  mkdir -p "$scratch/$target"
  echo "fuzz.sh: fuzz_$target, $runs inputs" >&2
  if ! build/fuzz/tests/fuzz/fuzz_$target -runs="$runs" -seed=1 -max_len=4096 -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$scratch/$target-" \
      "$scratch/$target" "tests/fuzz/corpus/$target" 2>"$scratch/$target.log"; then
    tail -n 40 "$scratch/$target.log" >&2
    keep=$(mktemp -d "${TMPDIR:-/tmp}/wmr_fuzz_crash.XXXXXX")
    cp "$scratch/$target"-* "$keep/" 2>/dev/null || true
    echo "fuzz.sh: fuzz_$target failed; its input is in $keep/" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$scratch/$target.log" >&2 || true
  fi
done
exit $status
