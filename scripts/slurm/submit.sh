#!/usr/bin/env bash
# submit.sh [--wait] CAMPAIGN SHARDS OUT_DIR [sbatch option...]
#
# Runs a campaign on a Slurm cluster: a job array of SHARDS tasks, one shard each
# (bench-shard.sbatch, `fdit bench CAMPAIGN --shard i/SHARDS`), then a merge job that starts
# when every task has succeeded (bench-merge.sbatch): OUT_DIR/runs.jsonl, its OMPL logs and
# OUT_DIR/table.md. With --wait, sbatch --wait blocks until the array and then the merge end.
# FDIT (default: build/fdit of this checkout) names the executable; the sbatch options (e.g.
# --partition=..., --cpus-per-task=2) go to both jobs. The cluster's nodes must see the same
# paths (a shared file system).
set -euo pipefail
wait=()
if [ "${1:-}" = "--wait" ]; then wait=(--wait); shift; fi
if [ $# -lt 3 ]; then
  echo "usage: $0 [--wait] CAMPAIGN SHARDS OUT_DIR [sbatch option...]" >&2
  exit 2
fi
campaign=$(realpath "$1") shards=$2 out=$3
if ! [[ $shards =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: SHARDS must be a whole number of at least 1, not '$shards'" >&2
  exit 2
fi
shift 3
here=$(cd "$(dirname "$0")" && pwd)
fdit=$(realpath "${FDIT:-$here/../../build/fdit}")
mkdir -p "$out"
out=$(realpath "$out")
env=ALL,FDIT=$fdit,CAMPAIGN=$campaign,OUT_DIR=$out,SHARDS=$shards
if ! array=$(sbatch --parsable "${wait[@]}" --array=1-"$shards" --export="$env" \
  --output="$out/slurm-%A_%a.out" "$@" "$here/bench-shard.sbatch"); then
  echo "fdit: the array ${array%%;*} did not end well (its logs: $out/slurm-*.out); running" \
    "this again resumes every shard where it stopped" >&2
  exit 1
fi
array=${array%%;*}
echo "fdit: array job $array, $shards shards of $campaign -> $out"
merge=$(sbatch --parsable "${wait[@]}" --dependency=afterok:"$array" --export="$env" \
  --output="$out/slurm-%j-merge.out" "$@" "$here/bench-merge.sbatch")
merge=${merge%%;*}
echo "fdit: merge job $merge -> $out/runs.jsonl, $out/table.md"
