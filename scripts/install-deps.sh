#!/usr/bin/env bash
# Installs the Debian 12 packages Mote builds and tests with. Safe to rerun:
# it only calls apt-get when something is missing.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libglm-dev nlohmann-json3-dev libcli11-dev
  # io: the mesh files (OBJ, PLY) of mesh colliders, read through assimp
  libassimp-dev
  libgtest-dev libbenchmark-dev
  # renderer: OpenGL through libepoxy, headless EGL on Mesa (llvmpipe without a GPU), stb for PNG
  libepoxy-dev libegl-dev libgl-dev libegl1-mesa-dev libgl1-mesa-dri libstb-dev
  # editor: a GLFW window with Dear ImGui (its GLFW and OpenGL 3 backends are in libimgui.a); Xvfb for its smoke test
  libglfw3-dev libimgui-dev xvfb xauth
  # packaging: cpack's .deb reads the binaries' library needs with dpkg-shlibdeps (and file)
  dpkg-dev file
  # tests: the schemas' ranges (tests/schema, a standard JSON Schema validator, draft 2020-12) and the golden hashes
  python3 python3-jsonschema
  # the Python bindings (scripts/check-python.sh): a virtual environment and the headers to build against
  python3-venv python3-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
