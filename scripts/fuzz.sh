#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, ASan, UBSan) and runs each for a
# fixed number of inputs from its seed corpus, tests/fuzz/corpus/<target>/, with its
# dictionary, tests/fuzz/dict/<target>.dict, and a fixed seed. New inputs go to a scratch
# folder, not into the repository. A crash leaves its input in the scratch folder and fails
# the script: copy it into tests/fuzz/regressions/<target>/ (the replay test then runs it in
# every test run) and fix the bug.
#
#   scripts/fuzz.sh [RUNS] [MAX_LEN]   # RUNS per target (default 20000), MAX_LEN bytes (4096)
#   scripts/fuzz.sh --deep             # on demand: 2,000,000 inputs of up to 1 MiB per target,
#                                      # deep enough for nesting and size limits (hours)
#   scripts/fuzz.sh --built DIR RUNS   # the targets an existing build folder made (scripts/test.sh
#                                      # uses the asan build's, with edge coverage only)
set -euo pipefail
cd "$(dirname "$0")/.."

build=build/fuzz
if [[ ${1:-} == --built ]]; then
  build=$2
  runs=$3
  max_len=4096
  for target in scenario samples_csv urdf; do
    [[ -x $build/tests/fuzz/fuzz_$target ]] || { echo "fuzz.sh: $build has no fuzz_$target" >&2; exit 1; }
  done
else
  if [[ ${1:-} == --deep ]]; then
    runs=2000000
    max_len=1048576
  else
    runs=${1:-20000}
    max_len=${2:-4096}
  fi
  scripts/configure.sh fuzz
  cmake --build --preset fuzz
fi

scratch=$(mktemp -d "${TMPDIR:-/tmp}/wmr_fuzz.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
# intercept_tls_get_addr=0: docs/hardening.md#sanitizers-and-fuzzing (LeakSanitizer's own crash).
export ASAN_OPTIONS="intercept_tls_get_addr=0"
export LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1"
# Each target is one single-threaded process: they run side by side, and report in order.
fuzz_one() {
  local target=$1
  mkdir -p "$scratch/$target"
  "$build/tests/fuzz/fuzz_$target" -runs="$runs" -seed=1 -max_len="$max_len" \
    -dict="tests/fuzz/dict/$target.dict" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$scratch/$target-" \
    "$scratch/$target" "tests/fuzz/corpus/$target" 2>"$scratch/$target.log"
}
targets=(scenario samples_csv urdf)
declare -A pids
for target in "${targets[@]}"; do
  echo "fuzz.sh: fuzz_$target, $runs inputs of up to $max_len bytes" >&2
  fuzz_one "$target" &
  pids[$target]=$!
done
status=0
for target in "${targets[@]}"; do
  if ! wait "${pids[$target]}"; then
    tail -n 40 "$scratch/$target.log" >&2
    keep=$(mktemp -d "${TMPDIR:-/tmp}/wmr_fuzz_crash.XXXXXX")
    cp "$scratch/$target"-* "$keep/" 2>/dev/null || true
    echo "fuzz.sh: fuzz_$target failed; its input is in $keep/" >&2
    status=1
  else
    echo "fuzz.sh: fuzz_$target:" >&2
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$scratch/$target.log" >&2 || true
  fi
done
exit $status
