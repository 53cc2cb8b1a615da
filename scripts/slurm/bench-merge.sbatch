#!/usr/bin/env bash
# After the array: join its N shards into $OUT_DIR/runs.jsonl (with one OMPL benchmark log per
# problem beside it), write the table to $OUT_DIR/table.md. Fails when two shards overlap or a
# shard is of another campaign; says how many runs are missing when a task did not finish.
#SBATCH --job-name=fdit-bench-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${FDIT:?FDIT: the fdit executable}" "${OUT_DIR:?OUT_DIR: the folder of the shards}"
: "${SHARDS:?SHARDS: how many shards the array made}"
files=()
for ((i = 1; i <= SHARDS; ++i)); do files+=("$OUT_DIR/shard-$i-of-$SHARDS.jsonl"); done
exec "$FDIT" bench merge "${files[@]}" --out "$OUT_DIR/runs.jsonl" --table "$OUT_DIR/table.md" \
  ${FDIT_MERGE_ARGS:-}
