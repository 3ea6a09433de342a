#!/usr/bin/env bash
# Checks Mote as a host consumes it, from a Release build (cmake --preset
# release && cmake --build --preset release):
#  1. `cmake --install` into a temporary prefix holds the headers, libraries
#     and package files, and nothing of the build or source tree;
#  2. examples/host, its own CMake project, configures with find_package(mote)
#     against that prefix, builds, and plays scenes for a few frames headless
#     (EGL) and in a window (Xvfb), reaching `mote run`'s state hash;
#  3. the FetchContent route configures from the source folder;
#  4. `cpack` makes the .deb, whose contents (dpkg -x) hold the libraries,
#     headers, package, mote and mote-editor, and a host configures against it;
#  5. the Python module (scripts/check-python.sh) builds in a fresh virtual
#     environment against the installed package and passes its tests.
# Usage: scripts/check-embedding.sh [build folder, default build/release]
# MOTE_SKIP_PYTHON=1 leaves out step 5 (it needs the package index).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${1:-build/release}
work=$(mktemp -d "${TMPDIR:-/tmp}/mote-embedding.XXXXXX")
trap 'rm -rf "$work"' EXIT
step() { echo "== check-embedding: $*"; }
fail() { echo "check-embedding: FAILED: $*" >&2; exit 1; }

step "install into $work/prefix"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
prefix=$work/prefix
for f in include/mote/world.hpp include/mote/version.hpp include/mote/io/scene_file.hpp \
         include/mote/render/renderer.hpp lib/cmake/mote/moteConfig.cmake lib/cmake/mote/moteConfigVersion.cmake \
         lib/libmote_core.a lib/libmote_io.a lib/libmote_render_data.a lib/libmote_render.a bin/mote; do
  [[ -e $prefix/$f ]] || fail "the install has no $f"
done
# Nothing of this checkout may leak into what a host reads.
if grep -rl --fixed-strings "$root" "$prefix/lib/cmake" "$prefix/include"; then
  fail "the installed package names the source or build folder ($root)"
fi
if find "$prefix/include" -name '*.hpp' -exec grep -l '#include "[^m]' {} + | grep .; then
  fail "an installed header includes a private header"
fi

step "examples/host against the installed package"
cmake -S examples/host -B "$work/host" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/host" -j2 >/dev/null
host=$work/host/mote-host

mote_hash() {  # the state hash `mote run` reaches
  "$build/apps/mote/mote" run "$1" --frames "$2" --json 2>/dev/null |
    python3 -c 'import json, sys; print(json.load(sys.stdin)["state_hash"])'
}
host_hash() {  # the host's last line: "frames N, alive A, state hash H"
  sed -n 's/.*state hash \([0-9a-f]*\)$/\1/p' <<<"$1"
}
for scene in scenes/fountain.scene.json scenes/capsule_sparks.scene.json scenes/two_hoppers.scene.json; do
  expected=$(mote_hash "$scene" 90)
  out=$("$host" "$scene" --frames 90 --threads 3 --headless --png "$work/frame.png")
  [[ $(host_hash "$out") == "$expected" ]] || fail "$scene headless: $out, mote run gives $expected"
  [[ -s $work/frame.png ]] || fail "$scene headless: no PNG"
  echo "$scene headless: $out"
done
if command -v xvfb-run >/dev/null; then
  scene=scenes/fountain.scene.json
  expected=$(mote_hash "$scene" 60)
  out=$(xvfb-run -a "$host" "$scene" --frames 60 --threads 2)
  [[ $(host_hash "$out") == "$expected" ]] || fail "$scene in a window: $out, mote run gives $expected"
  echo "$scene in a window (Xvfb): $out"
fi
status=0
"$host" scenes/does-not-exist.scene.json --headless --frames 1 2>"$work/err" || status=$?
[[ $status == 1 ]] && grep -q "does-not-exist" "$work/err" || fail "a missing scene: exit $status, $(cat "$work/err")"

step "find_package asks for what it needs"
mkdir -p "$work/consumer"
cat >"$work/consumer/CMakeLists.txt" <<'EOF'
cmake_minimum_required(VERSION 3.25)
project(consumer LANGUAGES CXX)
find_package(mote 0.1 REQUIRED COMPONENTS core)
if(NOT TARGET mote::core OR TARGET mote::io OR TARGET mote::render)
  message(FATAL_ERROR "COMPONENTS core brought other targets")
endif()
find_package(mote 0.1 COMPONENTS render)
if(NOT TARGET mote::render OR NOT TARGET mote::render_data)
  message(FATAL_ERROR "COMPONENTS render did not bring mote::render and mote::render_data")
endif()
find_package(mote 0.1 QUIET COMPONENTS physics)
if(mote_FOUND)
  message(FATAL_ERROR "an unknown component was found")
endif()
find_package(mote 99 QUIET)
if(mote_FOUND)
  message(FATAL_ERROR "version 99 was found")
endif()
EOF
cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null

step "examples/host through FetchContent from the source folder (configure)"
cmake -S examples/host -B "$work/host-fetch" -G Ninja -DMOTE_HOST_SOURCE_DIR="$root" >/dev/null
targets=$(ninja -C "$work/host-fetch" -t targets all)
grep -q "^mote_core:" <<<"$targets" || fail "FetchContent: no mote_core target"
if grep -qE "^(mote_core_tests|mote-editor|mote):" <<<"$targets"; then
  fail "FetchContent: a subproject builds its tests or tools"
fi

step "cpack: the .deb"
(cd "$build" && cpack -G DEB -B "$work/deb" >/dev/null)
deb=$(ls "$work"/deb/mote_*.deb)
dpkg-deb -I "$deb" | grep -E "Package|Version|Depends"
dpkg -x "$deb" "$work/debroot"
for f in usr/bin/mote usr/bin/mote-editor usr/include/mote/world.hpp usr/include/mote/version.hpp \
         usr/lib/libmote_core.a usr/lib/cmake/mote/moteConfig.cmake usr/share/mote/scenes/fountain.scene.json; do
  [[ -e $work/debroot/$f ]] || fail "the .deb has no $f"
done
"$work/debroot/usr/bin/mote" --version
cmake -S "$work/consumer" -B "$work/consumer/deb-build" -DCMAKE_PREFIX_PATH="$work/debroot/usr" >/dev/null

if [[ ${MOTE_SKIP_PYTHON:-0} != 1 ]]; then
  step "the Python module against the installed package"
  MOTE_PYTHON_PIP_ARGS="-Ccmake.define.MOTE_PYTHON_USE_PACKAGE=ON -Ccmake.define.CMAKE_PREFIX_PATH=$prefix" \
    scripts/check-python.sh "$work/venv"
fi
step "all passed"
