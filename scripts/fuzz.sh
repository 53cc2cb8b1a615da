#!/usr/bin/env bash
# scripts/fuzz.sh TARGET SECONDS|--runs N [--chunk SECONDS] [libFuzzer options...]: open-ended
# fuzzing of one target (clang, libFuzzer, ASan + UBSan, in build-fuzz/:
# scripts/sanitized-build.sh), for SECONDS, or until N executions (--runs) made in chunks of at
# most --chunk seconds each (default 1200), each chunk a process of its own that goes on from
# the corpus the last one left; FDIT_FUZZ_LOCK names a command each chunk runs under (a
# machine's lock for heavy work, e.g. FDIT_FUZZ_LOCK=heavy). TARGET: scene, robot, trace,
# trace_zstd, index, recipe or campaign (fuzz/README.md says what each reads).
#
# It starts from the committed corpus (fuzz/corpus/TARGET), the past findings
# (fuzz/regressions/TARGET) and the shipped files; what it finds new goes to
# build-fuzz/corpus/TARGET, a finding (crash, leak, time-out, out of memory) to
# build-fuzz/crashes/ (and the script exits non-zero). `scripts/fuzz.sh TARGET --merge`
# minimises the committed corpus with what build-fuzz/corpus/TARGET holds (libFuzzer -merge=1).
# The last lines printed are libFuzzer's counts (stat::number_of_executed_units: the
# executions); --runs prints the total over the chunks.
set -euo pipefail
cd "$(dirname "$0")/.."
usage="usage: scripts/fuzz.sh scene|robot|trace|trace_zstd|index|recipe|campaign SECONDS|--runs N|--merge [--chunk SECONDS] [libFuzzer options]"
if [ $# -lt 2 ]; then
  echo "$usage" >&2
  exit 2
fi
target=${1#fuzz_}
shift
case "$target" in
  scene | robot | trace | trace_zstd | index | recipe | campaign) ;;
  *) echo "scripts/fuzz.sh: no fuzz target '$target' (scene, robot, trace, trace_zstd, index, recipe, campaign)" >&2; exit 2 ;;
esac
seconds=0 runs=0 chunk=1200 merge=0
case "$1" in
  --runs) runs=${2:?$usage}; shift 2 ;;
  --merge) merge=1; shift ;;
  *) seconds=$1; shift ;;
esac
if [ "${1:-}" = --chunk ]; then
  chunk=${2:?$usage}
  shift 2
fi
lock=()
[ -n "${FDIT_FUZZ_LOCK:-}" ] && read -r -a lock <<<"$FDIT_FUZZ_LOCK"

# trace_zstd shares trace's committed corpus: its harness compresses each input, so plain
# traces are what it starts from.
shared=$target
[ "$target" = trace_zstd ] && shared=trace
"${lock[@]}" bash scripts/sanitized-build.sh "fuzz_$target"
fuzzer=build-fuzz/fuzz/fuzz_$target
corpus=build-fuzz/corpus/$target
mkdir -p "$corpus" build-fuzz/crashes "fuzz/corpus/$shared"
inputs=("fuzz/corpus/$shared")
[ -d "fuzz/regressions/$target" ] && inputs+=("fuzz/regressions/$target")

if [ "$merge" = 1 ]; then
  # The fewest inputs (smallest first) that reach every edge the committed corpus and the new
  # ones reach, each cut to 4 KB (2 KB for traces and robots, whose headers and URDFs are most
  # of an input), so the committed corpus stays a few hundred KB. trace merges what trace_zstd
  # found too. The past findings stay where they are (both folders are replayed).
  [ "$target" = trace_zstd ] && { echo "scripts/fuzz.sh: merge trace (it takes trace_zstd's finds too)" >&2; exit 2; }
  max_len=4096
  case "$target" in trace | robot) max_len=2048 ;; esac
  found=("$corpus")
  [ "$target" = trace ] && [ -d build-fuzz/corpus/trace_zstd ] && found+=(build-fuzz/corpus/trace_zstd)
  fresh=build-fuzz/merged/$target
  rm -rf "$fresh"
  mkdir -p "$fresh"
  "${lock[@]}" "$fuzzer" -merge=1 -use_counters=0 -max_len="$max_len" -timeout=30 \
    -rss_limit_mb=2048 "$fresh" "fuzz/corpus/$target" "${found[@]}"
  rm -rf "fuzz/corpus/$target"
  mv "$fresh" "fuzz/corpus/$target"
  echo "fuzz/corpus/$target: $(find "fuzz/corpus/$target" -type f | wc -l) inputs," \
    "$(cat "fuzz/corpus/$target"/* | wc -c) bytes"
  exit 0
fi

# Seeds, made afresh from the shipped files each time.
seeds=build-fuzz/seeds/$target
rm -rf "$seeds"
mkdir -p "$seeds"
case "$target" in
  scene) cp scenes/*.yaml "$seeds"/ ;;
  # The harness's scene sits in its scratch folder, beside a link to scenes/.
  robot) sed 's#urdf: darko/#urdf: scenes/darko/#' scenes/darko-shelf.yaml >"$seeds/darko-shelf.yaml" ;;
  recipe) cp gallery/*.yaml "$seeds"/ ;;
  campaign) cp bench/*.yaml "$seeds"/ ;;
  index)
    # The index files of the harness's three traces as this checkout's fdit writes them: the
    # traces dated as the harness dates its copies (fuzz_index.cpp), so their fingerprints fit.
    if [ ! -x build/fdit ]; then bash scripts/build.sh >/dev/null; fi
    work=build-fuzz/seeds/index-traces
    rm -rf "$work"
    mkdir -p "$work"
    for f in fuzz/index-traces/corridor.*; do
      [ "${f%.sh}" = "$f" ] || continue
      cp "$f" "$work/"
      touch -d @1577836800 "$work/${f##*/}"
      build/fdit trace query "$work/${f##*/}" --query 0 >/dev/null
      cp "$work/${f##*/}.fdidx" "$seeds/"
    done
    ;;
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
fuzz() {
  "${lock[@]}" "$fuzzer" -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="build-fuzz/crashes/$target-" "$@" \
    "$corpus" "${inputs[@]}" "$seeds"
}
# The last line, whatever the mode: executions, their rate over the time the fuzzer ran
# (loading the corpus included), and the findings this run left in build-fuzz/crashes/.
findings_before=$(find build-fuzz/crashes -name "$target-*" -type f | wc -l)
done_runs=0 chunks=0 fuzz_seconds=0 status=0
summary() {
  local findings rate
  findings=$(($(find build-fuzz/crashes -name "$target-*" -type f | wc -l) - findings_before))
  rate=$(awk -v n="$done_runs" -v s="$fuzz_seconds" 'BEGIN { printf "%.0f", (s > 0 ? n / s : 0) }')
  echo "fuzz $target: $done_runs executions in $fuzz_seconds s ($rate exec/s) in $chunks" \
    "chunk(s), $findings finding(s)$([ "$findings" -gt 0 ] && echo " in build-fuzz/crashes/$target-*")"
}
# One libFuzzer process; adds its executions and seconds to the totals.
chunk() {
  local log=build-fuzz/fuzz-$target-chunk.log t0=$SECONDS rc=0
  fuzz "$@" > >(tee "$log") 2>&1 || rc=$?
  wait
  fuzz_seconds=$((fuzz_seconds + SECONDS - t0))
  chunks=$((chunks + 1))
  local made
  made=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  done_runs=$((done_runs + ${made:-0}))
  return "$rc"
}
if [ "$runs" = 0 ]; then
  chunk -max_total_time="$seconds" "$@" || status=$?
  summary
  exit "$status"
fi
# --runs N: chunks until N executions, each going on from the corpus the one before grew; a
# finding ends the run.
while [ "$done_runs" -lt "$runs" ]; do
  before=$done_runs
  chunk -max_total_time="$chunk" -runs=$((runs - done_runs)) "$@" || { status=$?; break; }
  [ "$done_runs" -gt "$before" ] || { echo "scripts/fuzz.sh: a chunk made no executions" >&2; status=1; break; }
  echo "scripts/fuzz.sh $target: $done_runs of $runs executions after $chunks chunk(s)"
done
summary
exit "$status"
