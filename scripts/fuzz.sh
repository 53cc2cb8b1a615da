#!/usr/bin/env bash
# scripts/fuzz.sh TARGET SECONDS [libFuzzer options...]: builds one fuzz target (clang,
# libFuzzer, ASan + UBSan, in build-fuzz/: scripts/sanitized-build.sh) and runs it for SECONDS
# on its seed corpus. TARGET: scene, trace, trace_zstd, recipe or campaign (fuzz/README.md says what each
# reads). The corpus grows in build-fuzz/corpus/TARGET between runs; a crash, leak or time-out
# is written to build-fuzz/crashes/ and the script exits non-zero. The last lines printed are
# libFuzzer's counts (stat::number_of_executed_units: the executions).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then
  echo "usage: scripts/fuzz.sh scene|trace|trace_zstd|recipe|campaign SECONDS [libFuzzer options]" >&2
  exit 2
fi
target=${1#fuzz_}
seconds=$2
shift 2
case "$target" in
  scene | trace | trace_zstd | recipe | campaign) ;;
  *) echo "scripts/fuzz.sh: no fuzz target '$target' (scene, trace, trace_zstd, recipe, campaign)" >&2; exit 2 ;;
esac

bash scripts/sanitized-build.sh "fuzz_$target"

# Seeds, made afresh from the shipped files each time (the corpus keeps what the fuzzer found).
seeds=build-fuzz/seeds/$target
rm -rf "$seeds"
mkdir -p "$seeds" "build-fuzz/corpus/$target" build-fuzz/crashes
case "$target" in
  scene) cp scenes/*.yaml "$seeds"/ ;;
  recipe) cp gallery/*.yaml "$seeds"/ ;;
  campaign) cp bench/*.yaml "$seeds"/ ;;
  trace | trace_zstd)
    # Small real traces, planned now by this checkout's fdit (built in build/ if missing).
    if [ ! -x build/fdit ]; then bash scripts/build.sh >/dev/null; fi
    plan=(build/fdit plan --scene scenes/corridor-2d.yaml --planner fdit --batches 1 --set samples_per_batch=4)
    "${plan[@]}" --trace "$seeds/full.jsonl" >/dev/null
    "${plan[@]}" --seed 2 --trace "$seeds/summary.jsonl" --trace-detail summary >/dev/null
    build/fdit plan --scene scenes/dw-r4.yaml --planner eit --batches 1 --set samples_per_batch=8 \
      --trace "$seeds/eit.fdtrace" >/dev/null
    build/fdit trace convert "$seeds/full.jsonl" "$seeds/full.fdtrace" >/dev/null
    head -c 3000 "$seeds/full.jsonl" >"$seeds/cut.jsonl"  # a cut-short trace reads up to the cut
    if [ "$target" = trace ]; then  # the harness of trace_zstd compresses its inputs itself
      build/fdit trace convert "$seeds/full.jsonl" "$seeds/full.jsonl.zst" >/dev/null
      build/fdit trace convert "$seeds/full.jsonl" "$seeds/full.fdtrace.zst" >/dev/null
    fi
    ;;
esac

# -timeout: one input taking 30 s is a hang (instrumented code is far slower than Release: a
# random_rectangles scene refused in 0.3 s took 9 s here); -rss_limit_mb: one input using 2 GB
# is unbounded memory.
exec build-fuzz/fuzz/"fuzz_$target" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="build-fuzz/crashes/$target-" "$@" \
  "build-fuzz/corpus/$target" "$seeds"
