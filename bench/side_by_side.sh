#!/bin/sh
# Two builds of vtc measured side by side on this machine: the same benchmarks
# of each, interleaved run by run (A B, then B A, ...), one process per
# measurement; prints the medians of the CPU seconds and the ratio new / base.
# For a change that must not slow anything down (a restructuring): the ratio
# of medians is the number to quote, since a shared machine moves both alike.
#
#   bench/side_by_side.sh --base BUILD_A --new BUILD_B [--runs 7] [--python PY]
#
# BUILD_X/bench must hold bench_vtc, bench_ens and bench_emd (cmake --build
# BUILD_X --target bench_vtc bench_ens bench_emd); PY must have numpy (the
# inputs of bench/pyemd_bench.py).  Measured: bench_vtc at 200 m and 2 km
# (element rail, Zhai) and on the modal rail; EEMD and CEEMDAN, 100 members,
# 1 thread, n = 1e4 (bench_ens); EMD preset emd, n = 1e5 (bench_emd, the median
# of its own 5 repetitions).
set -eu
base= new= runs=7 py=python3
while [ $# -gt 0 ]; do
    case $1 in
    --base) base=$2; shift 2 ;;
    --new) new=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --python) py=$2; shift 2 ;;
    *) echo "side_by_side.sh: unknown option $1" >&2; exit 64 ;;
    esac
done
[ -n "$base" ] && [ -n "$new" ] || { echo "usage: side_by_side.sh --base BUILD_A --new BUILD_B [--runs N] [--python PY]" >&2; exit 64; }
for b in "$base" "$new"; do
    for p in bench_vtc bench_ens bench_emd; do
        [ -x "$b/bench/$p" ] || { echo "side_by_side.sh: $b/bench/$p: not built" >&2; exit 66; }
    done
done
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$py" "$here/pyemd_bench.py" --gen "$work" --sizes "10000 100000" > /dev/null
res=$work/res.txt

# one measurement: TAG BUILD -> "tag variant cpu_s"
measure() {
    tag=$1 var=$2 b=$3
    case $tag in
    vtc200) c=$("$b/bench/bench_vtc" 200 | cut -d, -f6) ;;
    vtc2000) c=$("$b/bench/bench_vtc" 2000 | cut -d, -f6) ;;
    vtcmodal) c=$("$b/bench/bench_vtc" 200 rail_model=1 rail_length_m=0 dt_s=1e-4 | cut -d, -f6) ;;
    eemd | ceemdan)
        c=$("$b/bench/bench_ens" --input "$work/sines_10000.f64" --method "$tag" --threads 1 --reps 1 |
            sed -n 's/.* cpu=\([^ ]*\).*/\1/p') ;;
    emd) c=$("$b/bench/bench_emd" --input "$work/sines_100000.f64" --signal sines --preset emd |
        sed -n 's/.* cpu_s=\([^ ]*\).*/\1/p') ;;
    esac
    echo "$tag $var $c" >> "$res"
}

load0=$(cut -d' ' -f1-3 /proc/loadavg)
i=0
while [ "$i" -lt "$runs" ]; do
    for tag in vtc200 vtc2000 vtcmodal eemd ceemdan emd; do
        if [ $((i % 2)) -eq 0 ]; then
            measure $tag base "$base"; measure $tag new "$new"
        else
            measure $tag new "$new"; measure $tag base "$base"
        fi
    done
    i=$((i + 1))
done
load1=$(cut -d' ' -f1-3 /proc/loadavg)
"$py" - "$res" "$runs" "$load0" "$load1" <<'PY'
import sys, statistics as st
res, runs, l0, l1 = sys.argv[1:]
d = {}
for line in open(res):
    tag, var, c = line.split()
    d.setdefault(tag, {}).setdefault(var, []).append(float(c))
names = {"vtc200": "libvtc, 200 m (element rail, Zhai)", "vtc2000": "libvtc, 2 km",
         "vtcmodal": "libvtc, modal rail, 200 m", "eemd": "EEMD 100 members, n = 1e4, 1 thread",
         "ceemdan": "CEEMDAN 100 members, n = 1e4, 1 thread", "emd": "EMD preset emd, n = 1e5"}
print("| benchmark | base CPU s (median) | new CPU s (median) | new / base |")
print("|---|---:|---:|---:|")
for tag in ["vtc200", "vtc2000", "vtcmodal", "eemd", "ceemdan", "emd"]:
    b, n = st.median(d[tag]["base"]), st.median(d[tag]["new"])
    print("| %s | %.4g | %.4g | %.3f |" % (names[tag], b, n, n / b))
print()
print("%s interleaved runs; load average (1/5/15 min) at the start %s, at the end %s" % (runs, l0, l1))
PY
