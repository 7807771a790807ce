#!/usr/bin/env bash
# The stitching error of block processing (iemd --block N --overlap M, libemd
# emd_block_*) against the whole-record decomposition, on the seed's records
# (seed-paper.params, 300 km/h, wheelset-1 acceleration over the 100 m of
# irregularity, low-passed at 0.5 1/m as in scripts/seed-study) and on white
# noise (65 536 samples of libemd's generator, seed 1).  Writes DIR/stitch.csv
# (the table of docs/libemd.md section 11) and checks:
#  1. every block decomposition sums to the same signal as the whole one
#     (max deviation <= 1e-9 of max|x|: stitch_error's exit status);
#  2. single harmonic, IEMD-ENV and EMD, N = 4096 (34 m), M = 1024: the IMF
#     with the 0.1 1/m wave (> 99 % of the energy) within 0.5 % RMS of the
#     whole decomposition at the joins and in the interior;
#  3. white noise with a local sifting operator (EMD, exactly 10 sifts per
#     IMF), N = 4096, M = 1024: IMF1 and IMF2 within 1e-6 % away from the
#     joins (the same numbers to rounding) and within 0.01 % at the joins;
#     and the error over all samples at least 100x below that of hard
#     joins (M = 0);
#  4. the same noise with the default stopping rule (Rilling, global
#     counts): reported, not gated (the sift counts of a block differ from
#     the whole record's, so IMFs differ everywhere, not only at joins).
#   check_stitch.sh SOURCE_DIR BIN_DIR STITCH_ERROR DIR
set -euo pipefail
src=$1 bin=$2 se=$3 dir=$4
mkdir -p "$dir"
cd "$dir"
vtsim=$bin/vtsim iemd=$bin/iemd
paper=$src/data/params/seed-paper.params
irr10=(-i "harmonic:wavelength=10,depth=0.005,from=25,to=125")
irr5=(-i "harmonic:wavelength=5,depth=0.001,from=25,to=125")
record() { # file irregularity...
    local f=$1
    shift
    "$vtsim" -p "$paper" --speed 300 "$@" --channels x_m,a_w1_m_s2 |
        awk -F, 'NR == 1 { print "d_m,a_w1_m_s2"; next }
                 $1 >= 25 && $1 <= 125 { printf "%.15g,%s\n", $1 - 25, $2 }' > "$f"
}
record single.csv "${irr10[@]}"
record bi.csv "${irr10[@]}" "${irr5[@]}"
"$se" --noise 65536 1 > noise.csv

fail=0
bad() { echo "FAIL: $*"; fail=1; }
echo "case,method,N,M,component,energy_pct,err_pct,err_joins_pct,err_interior_pct,max_err_pct" > stitch.csv
# case file method N M label [iemd options...]
run() {
    local c=$1 f=$2 m=$3 N=$4 M=$5 label=$6
    shift 6
    "$iemd" -m "$m" -n 6 "$@" "$f" > "w_$c.csv"
    "$iemd" -m "$m" -n 6 "$@" --block "$N" --overlap "$M" "$f" > "b_$c.csv"
    if ! "$se" "w_$c.csv" "b_$c.csv" "$N" "$M" > "e_$c.csv" 2> "r_$c.txt"; then
        bad "$c $label N=$N M=$M: block rows do not sum to the signal ($(cat "r_$c.txt"))"
    fi
    tail -n +2 "e_$c.csv" | sed "s/^/$c,$label,$N,$M,/" >> stitch.csv
}
for m in iemd-env emd iemd; do
    run single single.csv $m 4096 1024 $m --lowpass 0.5
    run single single.csv $m 2048 512 $m --lowpass 0.5
    run bi bi.csv $m 4096 1024 $m --lowpass 0.5
    run bi bi.csv $m 4096 2048 $m --lowpass 0.5
done
run noise noise.csv emd 4096 1024 emd-fixed10 --stop fixed:10
run noise noise.csv emd 1024 256 emd-fixed10 --stop fixed:10
run noise noise.csv emd 4096 0 emd-fixed10 --stop fixed:10
run noise noise.csv emd 4096 1024 emd
run noise noise.csv emd 1024 256 emd
column -t -s, stitch.csv

# 2
awk -F, '$1 == "single" && ($2 == "iemd-env" || $2 == "emd") && $3 == 4096 && $5 == "imf1" {
             n++; if (!($6 > 99 && $8 <= 0.5 && $9 <= 0.5)) bad = 1 }
         END { exit bad || n != 2 }' stitch.csv ||
    bad "single harmonic: the 0.1 1/m IMF not within 0.5 % of the whole decomposition"
# 3
awk -F, '$1 == "noise" && $2 == "emd-fixed10" && $3 == 4096 && ($5 == "imf1" || $5 == "imf2") {
             if ($4 == 1024) { n++; e[$5] = $7; if (!($8 <= 0.01 && $9 <= 1e-6)) bad = 1 }
             else h[$5] = $7 }
         END { for (k in e) if (!(100 * e[k] <= h[k])) bad = 1; exit bad || n != 2 }' stitch.csv ||
    bad "white noise, fixed sifts: not exact away from the joins, or the overlap not 100x better than hard joins"
[ "$fail" -eq 0 ] && echo "block/stitch: all checks passed"
exit "$fail"
