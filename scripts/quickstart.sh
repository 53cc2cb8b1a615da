#!/usr/bin/env bash
# The README's first command: install, build, plan the corridor scene with FDIT*, trace it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
mkdir -p out
./build/fdit plan --scene scenes/corridor-2d.yaml --planner fdit --seed 1 --trace out/corridor.jsonl
./build/fdit trace info out/corridor.jsonl
