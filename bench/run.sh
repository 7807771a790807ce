#!/bin/sh
# Run the libemd benchmark next to PyEMD and write docs/benchmarks.md.
#
#   bench/run.sh --bench-emd BUILD/bench/bench_emd --python VENV/bin/python
#                [--out docs/benchmarks.md] [--work DIR] [--runs 3]
#                [--sizes "1000 10000 100000 1000000"] [--flags TEXT] [--cmd TEXT]
#
# Normally started by `cmake --build BUILD --target bench`.  The python must
# have numpy (inputs are generated with it); PyEMD (emd-signal) is timed when
# importable.  Every run loops over N and the two signals and times, one
# process each and side by side: libemd fixed10 (preset EMD), PyEMD FIXE=10,
# libemd preset PYEMD, and the IEMD presets as shipped.  The summary takes the
# median over runs of each process's median; ratios are taken within a run and
# then their median.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/.." && pwd)
bench_emd=
py=python3
out="$src/docs/benchmarks.md"
work=
runs=3
sizes="1000 10000 100000 1000000"
flags=unknown
cmd="bench/run.sh $*"

while [ $# -gt 0 ]; do
    case $1 in
    --bench-emd) bench_emd=$2; shift 2 ;;
    --python) py=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --flags) flags=$2; shift 2 ;;
    --cmd) cmd=$2; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1'" >&2; exit 64 ;;
    esac
done
[ -n "$bench_emd" ] && [ -x "$bench_emd" ] || { echo "run.sh: --bench-emd PATH required" >&2; exit 64; }
[ -n "$work" ] || work=$(dirname "$bench_emd")/bench-work
mkdir -p "$work"
res="$work/results.txt"
: > "$res"

"$py" "$here/pyemd_bench.py" --gen "$work" --sizes "$sizes" || {
    echo "run.sh: $py cannot generate the inputs (numpy missing?)" >&2; exit 69; }
have_pyemd=0
if "$py" -c 'import PyEMD' 2>/dev/null; then have_pyemd=1; fi

info="$work/info.txt"
{
    echo "date=$(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "cpu=$(lscpu 2>/dev/null | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)"
    echo "nproc=$(nproc)"
    echo "kernel=$(uname -sr)"
    echo "os=$(. /etc/os-release 2>/dev/null && echo "$PRETTY_NAME")"
    echo "load_start=$(cut -d' ' -f1-3 /proc/loadavg)"
    echo "flags=$flags"
    echo "cmd=$cmd"
    echo "runs=$runs"
    echo "sizes=$sizes"
    echo "git=$(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo none)"
    # the library sources may be uncommitted: identify them by content
    echo "libsrc=$(cat "$src"/lib/emd/*.c "$src"/lib/emd/*.h 2>/dev/null | sha256sum | cut -c1-12)"
    echo "libsrc_dirty=$(git -C "$src" status --porcelain -- lib/emd 2>/dev/null | wc -l)"
    echo "python=$("$py" -c 'import platform; print(platform.python_version())')"
    echo "numpy=$("$py" -c 'import numpy; print(numpy.__version__)')"
    if [ $have_pyemd = 1 ]; then
        echo "pyemd=$("$py" -c 'import PyEMD; print(PyEMD.__version__)')"
        echo "scipy=$("$py" -c 'import scipy; print(scipy.__version__)')"
    fi
} > "$info"

r=1
while [ "$r" -le "$runs" ]; do
    for n in $sizes; do
        for sig in sines noise; do
            f="$work/${sig}_$n.f64"
            echo "run $r/$runs: $sig N=$n" >&2
            for setting in emd pyemd-py pyemd iemd-efm iemd-env; do
                if [ $setting = pyemd-py ]; then
                    [ $have_pyemd = 1 ] || continue
                    line=$("$py" "$here/pyemd_bench.py" --input "$f" --signal "$sig")
                else
                    extra=
                    # the IEMD rows are for information: one call at 1e6
                    # (IEMD on 1e6 noise takes minutes: run it in the first run only)
                    case $setting in iemd-*)
                        if [ "$n" -ge 1000000 ]; then
                            [ "$r" -eq 1 ] || continue
                            extra="--reps 1 --warmup 0"
                        fi ;;
                    esac
                    line=$("$bench_emd" --input "$f" --signal "$sig" --preset $setting $extra)
                fi
                echo "run=$r $line" >> "$res"
            done
        done
    done
    r=$((r + 1))
done
echo "load_end=$(cut -d' ' -f1-3 /proc/loadavg)" >> "$info"

mkdir -p "$(dirname "$out")"
python3 "$here/summarise.py" --results "$res" --info "$info" > "$out.tmp"
# keep the sections of the other benchmarks (bench/run_vtc.sh, run_ens.sh:
# each starts with a "<!-- name -->" line, see bench/section.py)
if [ -f "$out" ] && grep -q '^<!-- [a-z]* -->' "$out"; then
    printf '\n' >> "$out.tmp"
    sed -n '/^<!-- [a-z]* -->/,$p' "$out" >> "$out.tmp"
fi
mv "$out.tmp" "$out"
echo "run.sh: wrote $out (raw results: $res)" >&2
