#!/usr/bin/env bash
# The inspector as one web page: build-web/fdit-inspect.html (WebAssembly + WebGL2, everything
# inlined: it opens offline from file://). README, "The inspector in a browser".
#
#   bash scripts/web.sh                        third-party libraries (once), then the page
#   bash scripts/web.sh --deps                 only the third-party libraries
#   bash scripts/web.sh --embed TRACE OUT.html a copy of the built page that opens TRACE
#                                              (embedded: OUT.html alone is all one needs)
#
# The compiler is Debian's emscripten package (3.1.6 in Debian 12). Debian ships the libraries
# the inspector links (Dear ImGui, yaml-cpp, zstd, ...) only as binaries for the host, so they
# are compiled here from Debian's own source packages of the same versions, fetched with
# `apt-get source` through a sources list and state folder of our own (build-web/apt/; the
# system's apt configuration is read for its mirror, never changed). Sources, builds and the
# installed libraries stay in build-web/ and are reused: a second run builds only fdit.
# Header-only dependencies (Eigen, nlohmann-json) come from the host's -dev packages, which
# are the same for any target.
set -euo pipefail
# --embed's files as given, before the cd below.
[ "${1:-}" = --embed ] && [ $# -eq 3 ] && set -- --embed "$(realpath -m "$2")" "$(realpath -m "$3")"
cd "$(dirname "$0")/.."
root=$PWD
web=$root/build-web
prefix=$web/prefix
jobs=${FDIT_JOBS:-2}
say() { echo "web: $*"; }
die() { echo "web: error: $*" >&2; exit 1; }
usage() { echo "usage: $0 [--deps | --embed TRACE OUT.html]" >&2; exit 2; }

# The page with TRACE in its empty <script id="fdit-trace"> (base64; the name is what the
# inspector and its messages call the file). Needs the built page, not the toolchain.
embed() {
  local trace=$1 out=$2 page=$web/fdit-inspect.html
  [ -f "$page" ] || die "$page is not built yet (bash scripts/web.sh)"
  [ -f "$trace" ] || die "$trace: no such file"
  local marker='<script type="application/octet-stream" id="fdit-trace" data-name=""></script>'
  [ "$(grep -c -x -F "$marker" "$page")" = 1 ] || die "$page has no empty trace slot"
  local name
  name=$(basename "$trace" | tr -c 'A-Za-z0-9._+\n-' '_')
  {
    sed -n "1,/^<script type=\"application\/octet-stream\" id=\"fdit-trace\"/p" "$page" | sed '$d'
    printf '<script type="application/octet-stream" id="fdit-trace" data-name="%s">\n' "$name"
    base64 -w 100 "$trace"
    printf '</script>\n'
    sed "1,/^<script type=\"application\/octet-stream\" id=\"fdit-trace\"/d" "$page"
  } >"$out.part"
  mv "$out.part" "$out"
}

only_deps=0
case ${1:-} in
  "") ;;
  --deps) [ $# -eq 1 ] || usage; only_deps=1 ;;
  --embed) [ $# -eq 3 ] || usage; embed "$2" "$3"; exit 0 ;;
  *) usage ;;
esac

for tool in emcc em++ emar emcmake dpkg-source apt-get cmake ninja; do
  command -v "$tool" >/dev/null ||
    die "$tool not found (bash scripts/deps.sh --web installs Debian's emscripten and what it needs)"
done
# Emscripten's JS tools need Debian's node modules; a node from elsewhere does not see them.
export NODE_PATH=${NODE_PATH:-/usr/share/nodejs}
mkdir -p "$web" "$prefix/include" "$prefix/lib"

# --- Debian's source packages, through apt configuration of our own -------------------------

apt_dir=$web/apt
export APT_CONFIG=$apt_dir/apt.conf

# deb-src entries for the Debian mirrors the system's own sources name (any form: one-line
# .list files or deb822 .sources), bookworm suites only; deb.debian.org when none is found.
write_sources() {
  mkdir -p "$apt_dir/sources.list.d" "$apt_dir/preferences.d" "$apt_dir/apt.conf.d" \
    "$apt_dir/state/lists/partial" "$apt_dir/cache/archives/partial"
  local found
  found=$(
    {
      cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
        awk '$1 == "deb" { i = 2; if ($2 ~ /^\[/) { while ($i !~ /\]$/) i++; i++ }
                           print $i, $(i + 1) }'
      cat /etc/apt/sources.list.d/*.sources 2>/dev/null |
        awk 'function flush() { if (types ~ /(^| )deb( |$)/) { n = split(suites, s, " ")
                                  for (k = 1; k <= n; k++) print uris, s[k] }
                                types = uris = suites = "" }
             /^[ \t]*$/ { flush(); next }
             /^Types:/ { sub(/^Types:[ \t]*/, ""); types = $0 }
             /^URIs:/ { sub(/^URIs:[ \t]*/, ""); uris = $1 }
             /^Suites:/ { sub(/^Suites:[ \t]*/, ""); suites = $0 }
             END { flush() }'
    } | awk '$2 ~ /^bookworm/' | sort -u
  )
  [ -n "$found" ] || found="http://deb.debian.org/debian bookworm"
  : >"$apt_dir/sources.list"
  while read -r uri suite; do
    echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $uri $suite main" \
      >>"$apt_dir/sources.list"
  done <<<"$found"
  cat >"$apt_dir/apt.conf" <<EOF
Dir::State "$apt_dir/state";
Dir::State::status "/var/lib/dpkg/status";
Dir::Cache "$apt_dir/cache";
Dir::Etc::SourceList "$apt_dir/sources.list";
Dir::Etc::SourceParts "$apt_dir/sources.list.d";
Dir::Etc::Preferences "/dev/null";
Dir::Etc::PreferencesParts "$apt_dir/preferences.d";
Dir::Etc::Parts "$apt_dir/apt.conf.d";
APT::Sandbox::User "root";
EOF
}

# Once per build-web/ (fetch runs in subshells: the mark is a file).
apt_update() {
  [ -f "$apt_dir/updated" ] && return
  write_sources
  say "reading Debian's source index ($(awk '{print $3, $4}' "$apt_dir/sources.list" | paste -sd, -))"
  apt-get update -qq >/dev/null || die "apt-get update of the source index failed ($apt_dir)"
  touch "$apt_dir/updated"
}

# fetch PACKAGE UPSTREAM: unpacks Debian's source package PACKAGE whose upstream version starts
# with UPSTREAM (Debian's patches applied) into build-web/src/, once; prints its folder.
fetch() {
  local package=$1 upstream=$2 stamp=$web/src/$1.dir
  if [ -f "$stamp" ] && [ -d "$(cat "$stamp")" ]; then
    cat "$stamp"
    return
  fi
  apt_update >&2
  mkdir -p "$web/src/$package.tmp"
  local versions version
  versions=$(apt-cache showsrc "$package" 2>/dev/null | awk '/^Version:/ { print $2 }' |
    sort -u -r -V)
  for version in $versions; do
    local bare=${version#*:}
    case $bare in "$upstream"*) ;; *) continue ;; esac
    if (cd "$web/src/$package.tmp" && apt-get source -qq "$package=$version" >/dev/null 2>&1); then
      local dir
      dir=$(find "$web/src/$package.tmp" -mindepth 1 -maxdepth 1 -type d | head -n 1)
      rm -rf "$web/src/$package"
      mv "$dir" "$web/src/$package"
      rm -rf "$web/src/$package.tmp"
      echo "$web/src/$package" >"$stamp"
      echo "$package $version" >>"$web/src/versions.txt"
      echo "web: source $package $version" >&2
      echo "$web/src/$package"
      return
    fi
    rm -rf "${web:?}/src/$package.tmp"/*
  done
  die "no source package $package $upstream* could be fetched (versions listed: ${versions:-none})"
}

# --- the third-party builds -----------------------------------------------------------------

# C++ exceptions carry every error message (Emscripten leaves catching off unless asked).
flags=(-O2 -fexceptions)
built() { [ -f "$prefix/.$1" ]; }
mark() { touch "$prefix/.$1"; }

# cmake_lib NAME SOURCE_DIR [CMAKE ARGUMENTS...]: the project's own CMake build, installed.
cmake_lib() {
  local name=$1 source=$2
  shift 2
  say "building $name (CMake)"
  rm -rf "$web/third/$name"
  emcmake cmake -S "$source" -B "$web/third/$name" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_FIND_ROOT_PATH="$prefix" -DBUILD_SHARED_LIBS=OFF -DBUILD_TESTING=OFF \
    -DCMAKE_C_FLAGS="${flags[*]}" -DCMAKE_CXX_FLAGS="${flags[*]}" "$@" \
    >"$web/third/$name.log" 2>&1 || die "configuring $name failed: $web/third/$name.log"
  cmake --build "$web/third/$name" -j"$jobs" >>"$web/third/$name.log" 2>&1 ||
    die "building $name failed: $web/third/$name.log"
  cmake --install "$web/third/$name" >>"$web/third/$name.log" 2>&1 ||
    die "installing $name failed: $web/third/$name.log"
}

# archive NAME COMPILER [FLAGS...] -- SOURCES...: compiles SOURCES into lib/libNAME.a, for
# packages whose build is a Makefile for the host.
archive() {
  local name=$1 compiler=$2
  shift 2
  local args=()
  while [ "$1" != "--" ]; do
    args+=("$1")
    shift
  done
  shift
  local objects=$web/third/$name
  rm -rf "$objects"
  mkdir -p "$objects"
  say "building $name ($# files)"
  local i=0 pids=() source
  for source in "$@"; do
    i=$((i + 1))
    "$compiler" "${flags[@]}" "${args[@]}" -c "$source" -o "$objects/$i.o" &
    pids+=($!)
    if [ ${#pids[@]} -ge "$jobs" ]; then
      wait "${pids[0]}" || die "compiling $name failed"
      pids=("${pids[@]:1}")
    fi
  done
  for pid in "${pids[@]}"; do wait "$pid" || die "compiling $name failed"; done
  rm -f "$prefix/lib/lib$name.a"
  emar rcs "$prefix/lib/lib$name.a" "$objects"/*.o
}

mkdir -p "$web/third" "$web/src"

if ! built zstd; then
  src=$(fetch libzstd 1.5.4)
  cmake_lib zstd "$src/build/cmake" -DZSTD_BUILD_PROGRAMS=OFF -DZSTD_BUILD_SHARED=OFF \
    -DZSTD_BUILD_STATIC=ON -DZSTD_BUILD_TESTS=OFF -DZSTD_MULTITHREAD_SUPPORT=OFF \
    -DZSTD_LEGACY_SUPPORT=OFF
  mark zstd
fi

if ! built yaml-cpp; then
  src=$(fetch yaml-cpp 0.7.0)
  cmake_lib yaml-cpp "$src" -DYAML_CPP_BUILD_TESTS=OFF -DYAML_CPP_BUILD_TOOLS=OFF \
    -DYAML_CPP_BUILD_CONTRIB=OFF -DYAML_BUILD_SHARED_LIBS=OFF
  mark yaml-cpp
fi

if ! built libdeflate; then
  src=$(fetch libdeflate 1.14)
  archive deflate emcc -I"$src" -- "$src"/lib/*.c "$src"/lib/*/*.c
  cp "$src/libdeflate.h" "$prefix/include/"
  mark libdeflate
fi

# Debian's libimgui is built against Debian's stb (its Makefile, from the package's patch):
# the same here, with stb's two implementations compiled once beside it.
if ! built imgui; then
  stb=$(fetch libstb 0.0~git20220908)
  src=$(fetch imgui 1.86)
  mkdir -p "$prefix/include/stb" "$prefix/include/imgui/backends" "$web/third/gen"
  cp "$stb"/stb_truetype.h "$stb"/stb_rect_pack.h "$prefix/include/stb/"
  cp "$src"/*.h "$prefix/include/imgui/"
  cp "$src"/backends/imgui_impl_glfw.h "$prefix/include/imgui/backends/"
  printf '%s\n' '#define STB_TRUETYPE_IMPLEMENTATION' '#define STB_RECT_PACK_IMPLEMENTATION' \
    '#include <stb_rect_pack.h>' '#include <stb_truetype.h>' >"$web/third/gen/stb.c"
  archive stb emcc -I"$prefix/include/stb" -- "$web/third/gen/stb.c"
  # Input through its GLFW backend (GLFW's header is Emscripten's own); fdit draws the UI with
  # a renderer of its own (viz/fdit/viz/inspector/gl3_renderer.h).
  archive imgui em++ -std=c++17 -I"$src" \
    -DIMGUI_DISABLE_STB_RECT_PACK_IMPLEMENTATION -DIMGUI_STB_RECT_PACK_FILENAME='<stb_rect_pack.h>' \
    -DIMGUI_DISABLE_STB_TRUETYPE_IMPLEMENTATION -DIMGUI_STB_TRUETYPE_FILENAME='<stb_truetype.h>' \
    -I"$prefix/include/stb" -- \
    "$src"/imgui.cpp "$src"/imgui_draw.cpp "$src"/imgui_tables.cpp "$src"/imgui_widgets.cpp \
    "$src"/backends/imgui_impl_glfw.cpp
  mark imgui
fi

# URDF parsing (robot traces embed their robot's URDF): urdfdom and what it reads with.
if ! built tinyxml; then
  src=$(fetch tinyxml 2.6.2)
  archive tinyxml em++ -DTIXML_USE_STL -- "$src"/tinyxml.cpp "$src"/tinystr.cpp \
    "$src"/tinyxmlerror.cpp "$src"/tinyxmlparser.cpp
  cp "$src"/tinyxml.h "$src"/tinystr.h "$prefix/include/"
  mark tinyxml
fi

if ! built console-bridge; then
  src=$(fetch console-bridge 1.0.1)
  cmake_lib console-bridge "$src"
  mark console-bridge
fi

if ! built urdfdom-headers; then
  src=$(fetch urdfdom-headers 1.0.5)
  cmake_lib urdfdom-headers "$src"
  mark urdfdom-headers
fi

# Only the model parser (the library fdit links); its CMake builds shared libraries and tools.
if ! built urdfdom; then
  src=$(fetch urdfdom 3.0.1)
  archive urdfdom_model em++ -std=c++17 -DTIXML_USE_STL -I"$src/urdf_parser/include" \
    -I"$prefix/include" -- "$src"/urdf_parser/src/{model,link,joint,pose}.cpp
  cp -r "$src/urdf_parser/include/urdf_parser" "$prefix/include/"
  mark urdfdom
fi

# Collision checks: reading a robot scene checks its start and goal, as on the desktop.
if ! built libccd; then
  src=$(fetch libccd 2.1)
  # (libm is part of Emscripten's libc; its find_library finds no file of it.)
  cmake_lib libccd "$src" -DENABLE_DOUBLE_PRECISION=ON -DBUILD_DOCUMENTATION=OFF -DLIBM_LIBRARY=m
  mark libccd
fi

if ! built fcl; then
  src=$(fetch fcl 0.7.0)
  cmake_lib fcl "$src" -DFCL_WITH_OCTOMAP=OFF -DFCL_STATIC_LIBRARY=ON -DFCL_USE_X64_SSE=OFF \
    -DFCL_BUILD_TESTS=OFF -DEIGEN3_INCLUDE_DIR=/usr/include/eigen3
  mark fcl
fi

say "third-party libraries ready in $prefix ($(cat "$web/src/versions.txt" 2>/dev/null | wc -l) source packages)"
[ "$only_deps" -eq 1 ] && exit 0

# --- fdit: the core stages that read traces and the inspector, for the browser ---------------

build=$web/fdit
if [ ! -f "$build/CMakeCache.txt" ]; then
  say "configuring fdit (FDIT_WEB)"
  emcmake cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFDIT_WEB=ON \
    -DFDIT_WEB_PREFIX="$prefix" -DFDIT_WERROR=ON -DCMAKE_CXX_FLAGS="-fexceptions" \
    -DCMAKE_C_FLAGS="-fexceptions" >"$web/fdit-configure.log" 2>&1 ||
    die "configuring fdit failed: $web/fdit-configure.log"
fi
say "building fdit-inspect.html"
cmake --build "$build" -j"$jobs"
cp "$build/fdit-inspect.html" "$web/fdit-inspect.html"
say "$web/fdit-inspect.html ($(du -h "$web/fdit-inspect.html" | cut -f1))"
