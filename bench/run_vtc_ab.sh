#!/bin/sh
# libvtc, two builds side by side on bench_vtc's cases (one process per
# measurement, the order of the builds alternating run by run): the
# default (Timoshenko rail, 3 per bay, lumped), the Euler rail with 2 per
# bay, support defects, a wheel flat and the German-low random profile, each
# over LENGTH m at 350 km/h with the probes read after every step.  Prints a
# Markdown table of the median ns per step, the median over the runs of the
# new / base ratio within each run, and the real-time factors.
#   bench/run_vtc_ab.sh --base BUILD_A --new BUILD_B [--runs 5] [--length 2000]
# BUILD_X must hold bench/bench_vtc (Release).
set -eu
base= new= runs=5 len=2000
while [ $# -gt 0 ]; do
    case $1 in
    --base) base=$2; shift 2 ;;
    --new) new=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --length) len=$2; shift 2 ;;
    *) echo "run_vtc_ab.sh: unknown option $1" >&2; exit 64 ;;
    esac
done
[ -n "$base" ] && [ -n "$new" ] || { echo "usage: run_vtc_ab.sh --base BUILD_A --new BUILD_B [--runs N] [--length M]" >&2; exit 64; }
for b in "$base" "$new"; do
    [ -x "$b/bench/bench_vtc" ] || { echo "run_vtc_ab.sh: $b/bench/bench_vtc: not built" >&2; exit 66; }
done
res=$(mktemp)
trap 'rm -f "$res"' EXIT
load0=$(cut -d' ' -f1-3 /proc/loadavg)
one() { # RUN TAG BUILD ARGS...
    r=$1 tag=$2 b=$3
    shift 3
    echo "$r $tag $b $("$b/bench/bench_vtc" "$len" "$@")" >> "$res"
}
r=0
while [ "$r" -lt "$runs" ]; do
    if [ $((r % 2)) -eq 0 ]; then set -- "$base" "$new"; else set -- "$new" "$base"; fi
    for b in "$@"; do one "$r" default "$b"; done
    for b in "$@"; do one "$r" euler2 "$b" rail_beam=0 rail_elements_per_bay=2; done
    for b in "$@"; do one "$r" defects "$b" defects; done
    for b in "$@"; do one "$r" flat "$b" flat; done
    for b in "$@"; do one "$r" psd "$b" psd; done
    r=$((r + 1))
done
load1=$(cut -d' ' -f1-3 /proc/loadavg)
echo "$(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -n 1), nproc = $(nproc), $(date -u '+%Y-%m-%d %H:%M UTC'); load average (1/5/15 min) at the start $load0, at the end $load1; $runs interleaved runs, $len m"
echo
python3 - "$res" "$base" "$new" <<'PY'
import sys, statistics as st
res, base, new = sys.argv[1:]
d = {}
for line in open(res):
    r, tag, b, row = line.split()
    f = row.split(',')
    d.setdefault((tag, b), {})[int(r)] = (float(f[9 - 1]), float(f[8 - 1]))  # ns/step, rtf
names = {'default': 'default: Timoshenko, 3 per bay, lumped (harmonic)',
         'euler2': 'Euler, 2 per bay (rail_beam=0 rail_elements_per_bay=2)',
         'defects': 'default + 20 hanging sleepers + 20 weak fasteners',
         'flat': 'default + a 50 mm wheel flat', 'psd': 'default, German-low random profile'}
print('| case | ns/step base (median) | ns/step new (median) | **new / base** (median of the runs) | per run | real-time factor base / new |')
print('|---|---:|---:|---:|---|---:|')
for tag in ('default', 'euler2', 'defects', 'flat', 'psd'):
    a, b = d[(tag, base)], d[(tag, new)]
    rr = [b[r][0] / a[r][0] for r in sorted(a)]
    print('| %s | %.0f | %.0f | **%.3f** | %s | %.1f× / %.1f× |' % (
        names[tag], st.median(v for v, _ in a.values()), st.median(v for v, _ in b.values()),
        st.median(rr), ' '.join('%.2f' % x for x in rr),
        st.median(x for _, x in a.values()), st.median(x for _, x in b.values())))
PY
