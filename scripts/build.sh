#!/usr/bin/env bash
# Configures (once) and builds fdit in ./build, Release, warnings as errors.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DFDIT_WERROR=ON >/dev/null
fi
cmake --build build -j"${FDIT_JOBS:-2}"
