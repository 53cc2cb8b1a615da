#!/usr/bin/env bash
# Table I as a reproducible result: regenerates docs/results/ from scratch.
#
#   bash scripts/results.sh                    # run both campaigns (about 70 min on 2 cores), then
#                                              # the tables and plots
#   bash scripts/results.sh --from docs/results  # only the tables and plots, from saved runs
#
# The campaigns are bench/table1.yaml (the paper's six problems: eit, fdit and reference with
# k and r neighbours, 100 runs; five single-mechanism ablations of fdit, 20 runs) and
# bench/table1-darko.yaml (the same rows on the DARKO shelf task, 1.0 s, 15 trials). Their runs
# go to $FDIT_RESULTS_WORK (default out/results) with --resume, so an interrupted run of this
# script continues where it stopped; then they are compressed into docs/results/ beside
#   table1.md, table1-darko.md   the tables (medians with 99 % intervals, Mann-Whitney p)
#   fig6-PROBLEM.png, .svg       the paper's Fig. 6 per problem: eit, fdit, reference (k and r)
#   fig6-ablations-PROBLEM.png   the same for fdit's ablations beside eit and fdit
# FDIT_JOBS (default 2) runs at once. Run it on an otherwise idle machine: times are measured.
set -euo pipefail
cd "$(dirname "$0")/.."
from=""
if [ "${1:-}" = "--from" ]; then
  from=${2:?"--from needs a folder holding table1.jsonl.zst and table1-darko.jsonl.zst"}
elif [ $# -gt 0 ]; then
  echo "usage: bash scripts/results.sh [--from DIR]" >&2
  exit 2
fi
bash scripts/build.sh >/dev/null
fdit=./build/fdit
jobs=${FDIT_JOBS:-2}
docs=docs/results
campaigns=(table1 table1-darko)
# Ten rows are more than one plot's colours: the paper's rows, and the ablations beside fdit.
main_rows=(eit eit-r fdit fdit-r reference)
ablation_rows=(eit fdit fdit-noforce fdit-noinvalid fdit-onestep fdit-validk fdit-across)
mkdir -p "$docs"

if [ -z "$from" ]; then
  work=${FDIT_RESULTS_WORK:-out/results}
  mkdir -p "$work"
  for c in "${campaigns[@]}"; do
    echo "$c: started $(date -u +%FT%TZ)"
    $fdit bench "bench/$c.yaml" -j "$jobs" --resume --progress lines --out "$work/$c.jsonl" \
      >"$work/$c.out"
    echo "$c: ended $(date -u +%FT%TZ)"
    zstd -q -19 -f "$work/$c.jsonl" -o "$docs/$c.jsonl.zst"
  done
  from=$docs
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rm -f "$docs"/fig6-*.png "$docs"/fig6-*.svg
for c in "${campaigns[@]}"; do
  if ! [ "$from/$c.jsonl.zst" -ef "$docs/$c.jsonl.zst" ]; then cp "$from/$c.jsonl.zst" "$docs/"; fi
  zstd -q -d -f "$docs/$c.jsonl.zst" -o "$tmp/$c.jsonl"
  $fdit bench "bench/$c.yaml" --from "$tmp/$c.jsonl" --report "$tmp/$c.md" --plots "$tmp/main" \
    "${main_rows[@]/#/--plot-rows=}" >/dev/null
  $fdit bench --from "$tmp/$c.jsonl" --plots "$tmp/ablations" "${ablation_rows[@]/#/--plot-rows=}" \
    >/dev/null
  {
    echo "<!-- Made by scripts/results.sh; do not edit: docs/results/README.md says what it shows. -->"
    echo
    cat "$tmp/$c.md"
    echo
    echo "## How it was made"
    echo
    echo "The runs (\`$c.jsonl.zst\`, one JSON line a run: bench/README.md) were made with"
    echo
    echo "    fdit bench bench/$c.yaml -j $jobs --resume --out $c.jsonl"
    echo
    echo "and this page and the plots from them with"
    echo
    echo "    fdit bench bench/$c.yaml --from $c.jsonl --report $c.md --plots DIR \\"
    echo "      ${main_rows[*]/#/--plot-rows=}"
    echo "    fdit bench --from $c.jsonl --plots DIR2 ${ablation_rows[*]/#/--plot-rows=}"
    echo
    echo "both inside \`bash scripts/results.sh\` (\`--from docs/results\`: only the second)."
  } >"$docs/$c.md"
done
cp "$tmp"/main/fig6-*.png "$tmp"/main/fig6-*.svg "$docs/"
for f in "$tmp"/ablations/fig6-*.png; do cp "$f" "$docs/fig6-ablations-${f##*/fig6-}"; done
du -sh "$docs"
