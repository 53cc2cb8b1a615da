#!/usr/bin/env bash
# The README's first command: install, build, plan the corridor scene with FDIT*, trace it,
# and draw the paper's Fig. 3 panels.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
mkdir -p out
./build/fdit plan --scene scenes/corridor-2d.yaml --planner fdit --seed 1 --trace out/corridor.jsonl
./build/fdit trace info out/corridor.jsonl
# The paper's Fig. 3 from a pinned run: plans it (or reuses its trace) and prints the panels.
./build/fdit gallery gallery --out out/gallery --only fig3
