#!/usr/bin/env bash
# parallel_bench_test.sh FDIT SCRATCH
#
# The GNU parallel recipe (scripts/parallel/bench-hosts.sh) on this machine as its one host
# (":", two jobs at once): a small campaign in the repeatable mode (--batches) as 3 shards,
# merged, must give the table of a one-process run (but for t_init, the one clock in it).
# Exit 77 (ctest: skipped) when GNU parallel is not installed; .ci/run installs it.
set -euo pipefail
fdit=$(realpath "$1")
repo=$(cd "$(dirname "$0")/../.." && pwd)
command -v parallel >/dev/null || {
  echo "SKIP: GNU parallel is not installed (apt-get install -y parallel; .ci/run installs it)"
  exit 77
}
mkdir -p "$2"
s=$(mktemp -d "$(realpath "$2")/parallel.XXXXXX")
trap 'rm -rf "$s"' EXIT
fail() {
  echo "FAIL: $*"
  for f in "$s"/*.txt "$s"/out/parallel.log; do [ -f "$f" ] && { echo "--- $f"; cat "$f"; }; done
  exit 1
}
echo "2/:" >"$s/hosts"
# 2 problems x 2 planners x 3 runs = 12 runs; time_scale keeps a busy machine from cutting a
# run of two batches short.
cat >"$s/campaign.yaml" <<YAML
name: par
runs: 3
batches: 2
time_scale: 20
problems: [$repo/scenes/dw-r4.yaml, $repo/scenes/rr-r4.yaml]
planners: [eit, fdit]
YAML
FDIT=$fdit JOBS=1 timeout 120 bash "$repo/scripts/parallel/bench-hosts.sh" "$s/hosts" \
  "$s/campaign.yaml" 3 "$s/out" >"$s/recipe.txt" 2>&1 || fail "the recipe failed"
[ "$(wc -l <"$s/out/runs.jsonl")" -eq 12 ] || fail "runs.jsonl does not hold 12 runs"
[ "$(grep -c '^[0-9]' "$s/out/parallel.log")" -eq 3 ] || fail "the job log does not list 3 jobs"
for p in dw-r4 rr-r4; do
  [ -f "$s/out/runs.$p.log" ] || fail "no OMPL log for $p beside the merged runs"
done
timeout 60 "$fdit" bench "$s/campaign.yaml" -j 2 --out "$s/whole.jsonl" >"$s/whole.txt" 2>&1 ||
  fail "the one-process run failed"
table() { grep '^|' "$1" | awk -F'|' -v OFS='|' '{ $5 = ""; print }'; }
[ "$(table "$s/out/table.md" | wc -l)" -eq 6 ] || fail "the merged table lacks some of its 4 rows"
diff <(table "$s/out/table.md") <(table "$s/whole.txt") ||
  fail "the merged table differs from the one-process table"
echo "PASS: 3 shards through GNU parallel, merged, give the one-process table"
