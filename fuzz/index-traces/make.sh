#!/usr/bin/env bash
# fuzz/index-traces/make.sh: the three small real traces fuzz_index reads (fuzz/README.md), one
# run of corridor-2d (42 records: 3 batches, 15 queries, 2 solutions; two index checkpoints)
# in every encoding, planned by this checkout's build/fdit. A trace holds its start time and
# fdit's commit, so traces made again differ from the committed ones and the index files in
# fuzz/corpus/index (each names its trace's fingerprint) no longer fit them: after this, make
# the corpus again (scripts/fuzz.sh index --merge from a run of scripts/fuzz.sh index).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=fuzz/index-traces
build/fdit plan --scene scenes/corridor-2d.yaml --planner fdit --batches 2 \
  --set samples_per_batch=3 --trace "$out/corridor.fdtrace" >/dev/null
build/fdit trace convert "$out/corridor.fdtrace" "$out/corridor.fdtrace.zst" >/dev/null
build/fdit trace convert "$out/corridor.fdtrace" "$out/corridor.jsonl" >/dev/null
