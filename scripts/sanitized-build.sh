#!/usr/bin/env bash
# scripts/sanitized-build.sh [TARGET...]: configures (once) and builds build-fuzz/, the one
# instrumented build: clang with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's
# coverage hooks on every library. It serves both the fuzz targets (scripts/fuzz.sh) and the
# test suite under the sanitizers (scripts/sanitize.sh), so CI compiles the project twice, not
# three times. No TARGET: everything (tests, programs, fuzzers).
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
# -O1 and line tables only (cmake/FditSanitizers.cmake): a cold build of everything takes 5.6
# minutes on two cores here, against 13.7 with -O2 and full debug information, and the suite
# runs as fast; reports still name file and line.
if [ ! -f build-fuzz/CMakeCache.txt ]; then
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -DNDEBUG" \
    "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -DNDEBUG" -DFDIT_FUZZ=ON -DFDIT_BUILD_BENCH=OFF \
    "${launcher[@]}" >/dev/null
fi
cmake --build build-fuzz -j"${FDIT_JOBS:-2}" ${1:+--target "$@"}
