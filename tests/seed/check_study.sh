#!/usr/bin/env bash
# Run scripts/seed-study into DIR and check what the seed study must show
# (docs/seed-study.md §8):
#  1. with seed-paper.params every peak |a_w1| is within 0.8 % of the seed's
#     (the README's and docs/seed-study.md's claim; the largest is -0.78 %);
#  2. IEMD-EFM (mirror ends, low-passed) puts >= 99 % of the single-harmonic
#     response into one IMF whose mean spatial frequency is 0.1 1/m within
#     1 %, at every speed;
#  3. bi-harmonic: IEMD-EFM has one IMF at 0.2 1/m and one at 0.1 1/m (mean
#     frequency within 2 %), whose shares agree within 5 percentage points
#     with the energies of the responses to each harmonic alone;
#  4. the seed's comparison under its naive end condition: IEMD-EFM keeps
#     >= 99 % in the IMF at 0.1 1/m, EMD's IMF there holds < 50 %;
#  5. the power-law fit of the seed's own five peaks reproduces them within
#     0.5 % and our fit's exponent b is within 0.1 of the seed's;
#  6. every figure is well-formed XML with the expected number of panels
#     (xmllint; without it the test ends skipped, exit 77, after 1-5);
#  7. unfiltered (mirror ends), libemd's default IEMD puts >= 70 % of the
#     single-harmonic record's energy into its component at 0.1 1/m, at least
#     10 points more than EMD, at every speed (measured 2026-12-21: IEMD
#     76.7 / 90.2 / 99.2 / 98.0 / 98.7 %, EMD 31.7 / 52.3 / 59.5 / 51.9 /
#     71.8 % at 150 ... 350 km/h).
#   check_study.sh SOURCE_DIR BUILD_DIR DIR
set -euo pipefail
src=$1 build=$2 dir=$3
VTC_BUILD_DIR=$build VTC_JOBS=${VTC_JOBS:-2} "$src/scripts/seed-study" "$dir" > /dev/null
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# 1
awk -F, 'NR > 1 { d = $5 < 0 ? -$5 : $5; printf "peak %s %s km/h: seed %s, vtc %s (%+.3f %%)\n", $1, $2, $3, $4, $5
                  if (d > 0.8) bad = 1 } END { exit bad }' "$dir/peaks.csv" || bad "a peak is not within 0.8 % of the seed's"
[ "$(tail -n +2 "$dir/peaks.csv" | wc -l)" -eq 10 ] || bad "peaks.csv has not 10 rows"

# 2
awk -F, '$1 == "single" && $2 == "IEMD-EFM" && $3 == "mirror" {
             n++; printf "single IEMD-EFM mirror %s km/h: IMF%s %.3f %% at %.5f 1/m\n", $4, $6, $7, $8
             if (!($7 >= 99 && $8 > 0.099 && $8 < 0.101)) bad = 1 }
         END { exit bad || n != 5 }' "$dir/components.csv" || bad "single harmonic: IEMD-EFM not >= 99 % at 0.1 1/m"

# 3
awk -F, 'FNR == NR { if (FNR > 1) { e5[$1] = $2; e10[$1] = $3 }; next }
         $1 == "bi" && $2 == "IEMD-EFM" && $3 == "mirror" {
             n++; ex = ($5 == 0.2) ? e5[$4] : e10[$4]; d = $7 - ex; if (d < 0) d = -d
             printf "bi IEMD-EFM mirror %s km/h, %s 1/m: IMF%s %.3f %% at %.5f 1/m (alone: %.3f %%)\n", $4, $5, $6, $7, $8, ex
             if (!($6 != "" && $8 > 0.98 * $5 && $8 < 1.02 * $5 && d <= 5)) bad = 1 }
         END { exit bad || n != 10 }' "$dir/bi_expected.csv" "$dir/components.csv" ||
    bad "bi-harmonic: IEMD-EFM's two IMFs not at 0.2 and 0.1 1/m with the expected shares"

# 4
awk -F, '$1 == "single" && $3 == "endpoints" && ($2 == "IEMD-EFM" || $2 == "EMD") {
             printf "single %s endpoints %s km/h: IMF at 0.1 1/m holds %.3f %%\n", $2, $4, $7
             if ($2 == "IEMD-EFM" && $7 < 99) bad = 1
             if ($2 == "EMD" && $7 >= 50) bad = 1 }
         END { exit bad }' "$dir/components.csv" || bad "naive end condition: the seed's contrast does not appear"

# 7
awk -F, '$1 == "single" && $3 == "mirror-unfiltered" && ($2 == "IEMD" || $2 == "EMD") {
             p[$2, $4] = $7; v[$4] = 1 }
         END { for (s in v) { printf "single unfiltered %s km/h: IEMD %.3f %%, EMD %.3f %%\n", s, p["IEMD", s], p["EMD", s]
                              if (!(p["IEMD", s] >= 70 && p["IEMD", s] >= p["EMD", s] + 10)) bad = 1; n++ }
               exit bad || n != 5 }' "$dir/components.csv" ||
    bad "unfiltered: the default IEMD does not concentrate the single harmonic"

# 5
for c in single bi; do
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
             { printf "fit of the seed'\''s %s peaks: c %s b %s d %s\n", c, $h["c_1"], $h["b_1"], $h["d_m_s2"] }' \
        c=$c "$dir/records/fit_${c}_seedpeaks.csv"
    awk -F, 'FNR == NR { if (FNR == 1) for (i = 1; i <= NF; i++) h[$i] = i; else { C = $h["c_1"]; B = $h["b_1"]; D = $h["d_m_s2"] }; next }
             FNR > 1 { y = C * $1 ^ B + D; e = (y - $2) / $2; if (e < 0) e = -e; if (e > m) m = e }
             END { printf "  max relative misfit %.2e\n", m; exit m > 0.005 }' \
        "$dir/records/fit_${c}_seedpeaks.csv" "$dir/records/seed_peaks_$c.csv" || bad "fit of the seed's $c peaks"
    seedb=2.048; [ $c = bi ] && seedb=2.051
    awk -F, -v sb=$seedb 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
             { d = $h["b_1"] - sb; printf "vtc %s fit (seed-paper.params): b = %s (seed %s)\n", c, $h["b_1"], sb
               exit (d > 0.1 || d < -0.1) }' c=$c "$dir/records/fit_${c}_paper.csv" || bad "$c: exponent b far from the seed's"
done

# 6
if command -v xmllint > /dev/null 2>&1; then
    for f in "$dir"/*.svg; do
        xmllint --noout "$f" || bad "$f is not well-formed"
    done
    panels() { xmllint --xpath 'count(//*[local-name()="g"][@class="panel"])' "$1"; }
    [ "$(panels "$dir/fig2_single_acceleration.svg")" = 1 ] || bad "fig2: not one panel"
    for f in fig3_single_iemd fig4_single_emd fig5_single_eemd fig7_bi_iemd fig8_bi_emd fig9_bi_eemd; do
        [ "$(panels "$dir/$f.svg")" = 7 ] || bad "$f: not 7 panels (signal, 3 IMFs, 3 frequencies)"
    done
    [ "$(ls "$dir"/*.svg | wc -l)" -eq 9 ] || bad "not 9 figures"
else
    [ $fail = 0 ] && { echo "xmllint missing: checks 1-5 passed, the figures (6) not checked: skipped"; exit 77; }
fi
[ $fail = 0 ] && echo "seed study: all checks passed"
exit $fail
