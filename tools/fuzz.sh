#!/usr/bin/env bash
# Long fuzzing runs: builds the libFuzzer targets (the "fuzz" preset: clang, ASan + UBSan) and
# runs each over a copy of its committed seed corpus for a bounded time or number of executions.
#
#   tools/fuzz.sh [--ubsan-only] [SECONDS_PER_TARGET=60] [TARGET...]
#   tools/fuzz.sh [--ubsan-only] --runs EXECUTIONS [TARGET...]   (stops after EXECUTIONS inputs)
#
# A crash, a leak, a hang (-timeout) or an out-of-memory (-rss_limit_mb) stops that target and
# leaves the input that caused it in build-fuzz/fuzz-out/TARGET/ (crash-*, leak-*, timeout-*):
# add it to tests/fuzz/corpus/TARGET/ once fixed, so the test suite's short run keeps it.
#
# --ubsan-only fuzzes in the "fuzz-ubsan" build (UBSan alone: crashes, hangs, undefined
# behaviour) and then replays every input the run kept in its corpus once under ASan + UBSan +
# leak checking. For the mesh target: each input makes assimp allocate a 16 MiB buffer, which
# ASan maps afresh and faults in page by page (88 ms an input; about a day for 10^6).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=fuzz
if [ "${1:-}" = "--ubsan-only" ]; then
  preset=fuzz-ubsan
  shift
fi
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
if [ "$preset" != fuzz ]; then
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" --target "${targets[@]/#/fuzz_}"
fi
build=build-$preset
status=0
root=$(pwd)
for t in "${targets[@]}"; do
  out=$build/fuzz-out/$t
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
  if [ "$preset" != fuzz ]; then
    # Every input the run kept, once, under ASan + UBSan + leak checking (-runs=0: the corpus
    # only).
    echo "   replaying $(ls "$out/corpus" | wc -l) corpus inputs under ASan"
    if ! (cd "$out" && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp \
            ../../../build-fuzz/fuzz_$t corpus -runs=0 -timeout=10 -rss_limit_mb=2048 \
            -max_len=65536 2>asan-replay.log); then
      status=1
      echo "   FAILED under ASan: see $out/asan-replay.log"
    fi
  fi
done
exit $status
