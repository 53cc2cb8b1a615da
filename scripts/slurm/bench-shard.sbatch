#!/usr/bin/env bash
# One array task of a campaign: shard $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_TASK_COUNT (array
# indices 1..N), its runs into $OUT_DIR/shard-I-of-N.jsonl. Resubmitting resumes a shard: the
# runs it holds are skipped. submit.sh submits it; by hand:
#   sbatch --array=1-8 --cpus-per-task=2 \
#     --export=ALL,FDIT=$PWD/build/fdit,CAMPAIGN=$PWD/bench/paper.yaml,OUT_DIR=$PWD/out/bench/paper \
#     scripts/slurm/bench-shard.sbatch
#SBATCH --job-name=fdit-bench
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${FDIT:?FDIT: the fdit executable}" "${CAMPAIGN:?CAMPAIGN: the campaign file}"
: "${OUT_DIR:?OUT_DIR: the folder for the shards}"
i=${SLURM_ARRAY_TASK_ID:?run as an array task (sbatch --array=1-N)}
n=${SLURM_ARRAY_TASK_COUNT:?run as an array task (sbatch --array=1-N)}
mkdir -p "$OUT_DIR"
exec "$FDIT" bench "$CAMPAIGN" --shard "$i/$n" -j "${SLURM_CPUS_PER_TASK:-1}" --resume \
  --progress lines --out "$OUT_DIR/shard-$i-of-$n.jsonl" ${FDIT_BENCH_ARGS:-}
