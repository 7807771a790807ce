#!/bin/sh
# The lean workspace next to the full one: bench_emd's settings
# emd / emd-lean (EMD, 10 fixed sifts, max 10 IMFs) and emd-rilling /
# emd-rilling-lean (the EMD preset's Rilling stop, max 10 IMFs), f64 and f32,
# one process each, interleaved; writes section "lean" of OUT
# (docs/benchmarks.md) with bench/summarise_lean.py.
#
#   bench/run_lean.sh BENCH_EMD PYTHON OUT [RUNS] [SIZES]
# PYTHON must have numpy (bench/pyemd_bench.py --gen makes the inputs).
# Normally: cmake --build BUILD --target bench_lean.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
b=$1 py=$2 out=$3 runs=${4:-5} sizes=${5:-"1000 10000 100000"}
dir=$(dirname "$b")/bench-lean
mkdir -p "$dir"
"$py" "$here/pyemd_bench.py" --gen "$dir" --sizes "$sizes"
{
    echo "date=$(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "cpu=$(lscpu 2>/dev/null | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)"
    echo "nproc=$(nproc)"
    echo "kernel=$(uname -sr)"
    echo "cmd=cmake --build build --target bench_lean"
    echo "flags=${VTC_BENCH_FLAGS:-}"
} > "$dir/info.txt"
: > "$dir/results.txt"
r=1
while [ "$r" -le "$runs" ]; do
    for n in $sizes; do
        for sig in sines noise; do
            for real in "" --f32; do
                for s in emd emd-lean emd-rilling emd-rilling-lean; do
                    # shellcheck disable=SC2086
                    echo "run=$r $("$b" --input "$dir/${sig}_$n.f64" --signal "$sig" --preset "$s" $real)" >> "$dir/results.txt"
                done
            done
        done
    done
    r=$((r + 1))
done
python3 "$here/summarise_lean.py" "$dir/results.txt" "$dir/info.txt" |
    python3 "$here/section.py" "$out" lean
echo "run_lean.sh: wrote section 'lean' of $out"
