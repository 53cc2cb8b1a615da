#!/usr/bin/env bash
# Installs the Debian 12 packages fdit builds against, skipping quietly when all are present.
# --tests: also what only the tests use: pandas for the README's Python example, Chromium for
# the browser tests of the HTML pages and the web inspector (tests/browser), poppler-utils to
# look at PDF figures, clang for the fuzz targets (libFuzzer; scripts/fuzz.sh), clang-format-14
# for the format check (scripts/format.sh), and what
# --web installs (the test command builds the web inspector, whose test opens it).
# --web: Debian's emscripten and fonttools (to cut the embedded fonts), for the web inspector
# (scripts/web.sh).
# --cluster: also Slurm (slurm-wlm, munge) and GNU parallel, for the tests of the campaign
# scripts (scripts/slurm/, scripts/parallel/); CI installs them, a workstation rarely needs them
# (Debian's slurmd and munge packages start their services where systemd runs).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libompl-dev libeigen3-dev libcairo2-dev libosmesa6-dev libimgui-dev libgtest-dev
  libfcl-dev liburdfdom-dev libtinyxml-dev nlohmann-json3-dev libcli11-dev libyaml-cpp-dev libzstd-dev
  libnanoflann-dev libdeflate-dev
  libfontconfig-dev fonts-dejavu-core libglfw3-dev libgl-dev xvfb xauth
)
for option in "$@"; do
  case $option in
    --tests) packages+=(python3 python3-pandas chromium poppler-utils clang clang-format-14 emscripten dpkg-dev fonttools) ;;
    --web) packages+=(emscripten dpkg-dev fonttools) ;;
    --cluster) packages+=(slurm-wlm munge parallel) ;;
    *) echo "usage: $0 [--tests] [--web] [--cluster]" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "fdit: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
