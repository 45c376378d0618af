#!/usr/bin/env bash
# Long fuzzing runs: builds the libFuzzer targets (the "fuzz" preset: clang, ASan + UBSan) and
# runs each over a copy of its committed seed corpus for a bounded time or number of executions.
#
#   tools/fuzz.sh [SECONDS_PER_TARGET=60] [TARGET...]
#   tools/fuzz.sh --runs EXECUTIONS [TARGET...]     (no time limit: stops after EXECUTIONS inputs)
#
# A crash, a leak, a hang (-timeout) or an out-of-memory (-rss_limit_mb) stops that target and
# leaves the input that caused it in build-fuzz/fuzz-out/TARGET/ (crash-*, leak-*, timeout-*):
# add it to tests/fuzz/corpus/TARGET/ once fixed, so the test suite's short run keeps it.
set -euo pipefail
cd "$(dirname "$0")/.."
limit=(-max_total_time="${1:-60}")
what="${1:-60} s"
if [ "${1:-}" = "--runs" ]; then
  [ -n "${2:-}" ] || { echo "fuzz.sh: --runs needs a number of executions" >&2; exit 2; }
  limit=(-runs="$2")
  what="$2 executions"
  shift
fi
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario track png_heightmap f32_heightmap vehicle replay mesh input_config)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "${targets[@]/#/fuzz_}"
status=0
root=$(pwd)
for t in "${targets[@]}"; do
  out=build-fuzz/fuzz-out/$t
  rm -rf "$out" && mkdir -p "$out/corpus"
  cp tests/fuzz/corpus/$t/* "$out/corpus/"
  echo "== $t: $what"
  started=$SECONDS
  if ! (cd "$out" && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp \
          ../../fuzz_$t corpus "${limit[@]}" \
          -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 2>fuzz.log); then
    status=1
    echo "   FAILED: see $out/fuzz.log"
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$out/fuzz.log" | sed 's/^/   /'
  echo "   $((SECONDS - started)) s"
done
exit $status
