#!/bin/sh
# Builds the libFuzzer targets with clang under AddressSanitizer and
# UndefinedBehaviorSanitizer, then fuzzes each parser for a bounded time.
#   tests/fuzz/run.sh [seconds per target, default 60] [build folder, default build/fuzz]
# New inputs go to a scratch folder; a crash is written to
# tests/fuzz/crashes/<target>/ and the script fails. Keep crash files: the
# test suite replays them (tests/io/fuzz_corpus_test.cpp).
set -eu
seconds=${1:-60}
build=${2:-build/fuzz}
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"

CXX=${CXX:-clang++} cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMOTE_BUILD_FUZZERS=ON -DMOTE_SANITIZE=address,undefined \
  -DMOTE_BUILD_TESTS=OFF -DMOTE_BUILD_APPS=OFF -DMOTE_BUILD_BENCHMARKS=OFF -DMOTE_SKIP=render >/dev/null
cmake --build "$build" -j"${JOBS:-2}"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
status=0
for target in emitter_json scene_json emitter_binary scene_binary snapshot_binary snapshot_resume look_json look_binary; do
  mkdir -p "$scratch/$target" "tests/fuzz/crashes/$target"
  case $target in *_json) dict="-dict=tests/fuzz/json.dict" ;; *) dict="" ;; esac
  echo "fuzzing $target for ${seconds}s"
  if ! "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -max_len=32768 -timeout=10 \
       -rss_limit_mb=2048 -malloc_limit_mb=1024 $dict \
       -artifact_prefix="tests/fuzz/crashes/$target/" \
       "$scratch/$target" "tests/fuzz/corpus/$target" >"$scratch/$target.log" 2>&1; then
    tail -40 "$scratch/$target.log"
    status=1
  fi
  grep -E "^#[0-9]+[[:space:]]+DONE" "$scratch/$target.log" || true
done
exit $status
