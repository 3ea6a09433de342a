#!/usr/bin/env bash
# Format and lint, as CI runs them (.ci/run):
#   scripts/lint.sh [build folder with compile_commands.json, default build/release]
# clang-format (.clang-format) must leave every tracked C++ file as it is, and
# clang-tidy (.clang-tidy: bugprone, performance) must find nothing in the
# libraries (src/: core, io, render, presets; about 10 s a file). To fix the format in place:
#   git ls-files '*.cpp' '*.hpp' '*.h' '*.inl' | xargs clang-format -i
set -euo pipefail
build=${1:-build/release}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

echo "lint: clang-format"
git ls-files -z '*.cpp' '*.hpp' '*.h' '*.inl' | xargs -0 clang-format --dry-run -Werror

echo "lint: clang-tidy"
if [[ ! -f $build/compile_commands.json ]]; then
  echo "lint: $build/compile_commands.json is missing: configure that build first" >&2
  exit 2
fi
# The libraries as built: the apps, tests and benchmarks hold to the
# compiler's warnings only, which keeps this under 5 minutes on 2 cores.
# GCC's warning flags that clang does not know are not clang-tidy's business.
mapfile -t files < <(git ls-files 'src/*.cpp' | while read -r f; do
  grep -q "\"file\": \"$root/$f\"" "$build/compile_commands.json" && echo "$f"
done)
run-clang-tidy -quiet -p "$build" -j "${JOBS:-2}" -extra-arg=-Wno-unknown-warning-option \
  "${files[@]/#/$root/}" >"$build/clang-tidy.log" 2>&1 || status=$?
if [[ ${status:-0} -ne 0 ]] || grep -qE "(warning|error):" "$build/clang-tidy.log"; then
  grep -E -A3 "(warning|error):" "$build/clang-tidy.log" | head -200
  echo "lint: clang-tidy found problems (all of them in $build/clang-tidy.log)" >&2
  exit 1
fi
echo "lint: clean (${#files[@]} files)"
