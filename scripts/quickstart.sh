#!/usr/bin/env bash
# The README's first command: install, build, and run the main job on the corridor scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
mkdir -p out
./build/fdit plan --scene scenes/corridor-2d.yaml --planner fdit --seed 1
