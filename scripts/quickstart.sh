#!/usr/bin/env bash
# The README's first command: install, build, plan the corridor scene with FDIT* in the
# deterministic mode (--batches: the same run on every machine, whatever its speed), trace it,
# and draw the paper's Fig. 3. Everything it writes goes to out/:
#   out/corridor.fdtrace.zst  the trace, full detail, binary and compressed (about 2 MB)
#   out/corridor.jsonl        the same run at summary detail as JSON Lines, to read
#   out/corridor-csv/         tidy tables of it (fdit trace export) for pandas and friends
#   out/corridor-steps.html   one query's refinement steps, to step through in a browser
#   out/gallery/              Fig. 3 and its index.html
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
mkdir -p out
# 6 batches of 200 samples; --time only bounds a very slow machine, the batch limit ends the run.
./build/fdit plan --scene scenes/corridor-2d.yaml --planner fdit --seed 1 --batches 6 --time 60 \
  --trace out/corridor.fdtrace.zst
./build/fdit trace convert out/corridor.fdtrace.zst out/corridor.jsonl --detail summary
./build/fdit trace export out/corridor.fdtrace.zst --csv out/corridor-csv
./build/fdit render out/corridor.fdtrace.zst --pick most-steps --all-steps --zoom steps \
  --out out/corridor-steps.html
# The paper's Fig. 3 from a pinned run: plans it (or reuses its trace) and prints the panels.
./build/fdit gallery gallery --out out/gallery --only fig3
