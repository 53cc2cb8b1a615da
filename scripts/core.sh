#!/usr/bin/env bash
# The core alone: configures build-core/ with -DFDIT_VIZ=OFF (planners, trace files, scenes,
# bench and the fdit that draws nothing), builds it, runs its tests, and checks that nothing
# of the drawing stack (Cairo, OSMesa, Dear ImGui, fontconfig, GLFW, libGL) was looked for or
# linked. CI runs it after scripts/test.sh, which installs the packages.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${FDIT_JOBS:-2}"
cmake -S . -B build-core -G Ninja -DCMAKE_BUILD_TYPE=Release -DFDIT_WERROR=ON -DFDIT_VIZ=OFF \
  >/dev/null
cmake --build build-core -j"$jobs"
ctest --test-dir build-core -j"$jobs" --output-on-failure
if grep -E '^(CAIRO|OSMESA|IMGUI|FONTCONFIG|glfw3|OpenGL)_' build-core/CMakeCache.txt; then
  echo "core.sh: the core's configuration looked for a drawing package (above)" >&2
  exit 1
fi
mapfile -t programs < <(find build-core -type f -executable -name 'fdit*' ! -name '*.sh')
for program in "${programs[@]}"; do
  if ldd "$program" 2>/dev/null | grep -E 'libcairo|libOSMesa|libfontconfig|libglfw|libGL|libimgui'; then
    echo "core.sh: $program links a drawing library (above)" >&2
    exit 1
  fi
done
echo "core.sh: ${#programs[@]} programs built without the drawing stack; tests passed"
