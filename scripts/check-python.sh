#!/usr/bin/env bash
# Builds and tests the `mote` Python package in a fresh virtual environment:
# pip installs nanobind, scikit-build-core, numpy, pytest and matplotlib,
# then this repository (python/CMakeLists.txt through pyproject.toml), runs
# the pytest suite of python/tests and the example examples/python/sand_box.py.
#
#   scripts/check-python.sh [VENV]        (default build/python-venv; recreated)
#
# MOTE_PYTHON_PIP_ARGS passes extra options to `pip install .`, e.g. to link
# an installed Mote instead of building the libraries from this checkout:
#   MOTE_PYTHON_PIP_ARGS="-Ccmake.define.MOTE_PYTHON_USE_PACKAGE=ON -Ccmake.define.CMAKE_PREFIX_PATH=/opt/mote"
# Debian needs python3-venv and python3-dev (scripts/install-deps.sh).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
venv=${1:-$root/build/python-venv}
python=${PYTHON:-python3}

rm -rf "$venv"
"$python" -m venv "$venv"
pip=("$venv/bin/python" -m pip --disable-pip-version-check)
"${pip[@]}" install --quiet nanobind scikit-build-core numpy pytest matplotlib
# --no-build-isolation: build with the nanobind and scikit-build-core just
# installed rather than fetching them again into a throwaway environment.
# shellcheck disable=SC2086  # the extra options are words on purpose
"${pip[@]}" install --no-build-isolation ${MOTE_PYTHON_PIP_ARGS:-} "$root"

# From outside the checkout, so the tests import the installed package, not python/mote.
cd "$venv"
"$venv/bin/python" -m pytest -q -p no:cacheprovider "$root/python/tests"
"$venv/bin/python" "$root/examples/python/sand_box.py" --out "$venv/sand_box.png"
test -s "$venv/sand_box.png"
echo "check-python: the mote package builds, its tests pass and the example wrote $venv/sand_box.png"
