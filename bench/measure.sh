#!/usr/bin/env bash
# Runs the measurements of docs/benchmarks.md and writes their outputs to
# bench/results/. Usage, from the repository root, after the README's build:
#   bench/measure.sh [MOTE] [SECTION...]
# MOTE defaults to build/release/apps/mote/mote; SECTIONs (default: all) are
# cpu scaling taichi quality grounds fountain emitters micro. The Taichi peer
# needs its virtual environment (bench/peers/README.md) at $PEERS_VENV
# (default /tmp/peers-venv); it is skipped when that is missing.
set -euo pipefail

mote=${1:-build/release/apps/mote/mote}
shift || true
sections=${*:-cpu scaling taichi quality grounds fountain emitters micro}
out=bench/results
venv=${PEERS_VENV:-/tmp/peers-venv}
mkdir -p "$out"

run() {  # run NAME COMMAND...: prints and saves the output as NAME.txt
    local name=$1
    shift
    echo "== $name: $*"
    "$@" 2>&1 | tee "$out/$name.txt"
}

for section in $sections; do
    case $section in
        cpu)
            lscpu | grep -E "Model name|^CPU\(s\)|L2|L3" | tee "$out/cpu.txt"
            ;;
        scaling)
            run scaling-one-pass "$mote" bench scaling --threads 2 --iterations 1 --substeps 1 \
                --json "$out/scaling-one-pass.json"
            run scaling-default "$mote" bench scaling --threads 2 --no-triad --json "$out/scaling-default.json"
            ;;
        taichi)
            if [[ -x $venv/bin/python ]]; then
                for threads in 1 2; do
                    run "taichi-$threads-thread" "$venv/bin/python" bench/peers/taichi_bench.py --all \
                        --threads "$threads" --json "$out/taichi-$threads-thread.json"
                done
            else
                echo "== taichi: skipped, no virtual environment at $venv (see bench/peers/README.md)"
            fi
            ;;
        quality)
            run quality "$mote" bench quality --threads 2 --json "$out/quality.json"
            ;;
        grounds)
            run testing-grounds-one-pass "$mote" bench testing-grounds --threads 2 --iterations 1 --substeps 1 \
                --json "$out/testing-grounds-one-pass.json" --chart "$out/testing-grounds-one-pass.svg"
            run testing-grounds-default-quality "$mote" bench testing-grounds --threads 2 --only 7 8 9 10 11 12 \
                --json "$out/testing-grounds-default-quality.json"
            ;;
        fountain)
            for k in 1 2 3 4 5; do
                "$mote" run scenes/fountain.scene.json --threads 1 | grep "^world:"
            done 2>&1 | tee "$out/fountain.txt"
            ;;
        emitters)
            run emitters "$mote" bench emitters --threads 2 --json "$out/emitters.json"
            run emitters-480k "$mote" bench emitters --threads 2 --warmup 120 --json "$out/emitters-480k.json"
            ;;
        micro)
            micro=$(dirname "$(dirname "$(dirname "$mote")")")/benchmarks/mote_microbench
            if [[ -x $micro ]]; then
                run microbench "$micro" --benchmark_min_time=0.5 --benchmark_repetitions=3 \
                    --benchmark_report_aggregates_only=true
            else
                echo "== micro: skipped, no $micro"
            fi
            ;;
        *)
            echo "unknown section: $section" >&2
            exit 2
            ;;
    esac
done
