#!/bin/sh
# scripts/flat-impact at 100 km/h into a scratch folder: the two peaks of
# docs/vtc-model.md §10.5 (318.4 kN fresh 50 mm, 381.1 kN rounded 100 mm)
# within 0.1 %, the fresh flat's time off the rail 0.685 ms within one
# sample (5 us), and the figure well-formed SVG (xmllint; without it the
# test ends skipped, 77, after the numbers).  About 0.5 s.
#   check_flat_impact.sh SRCDIR BUILDDIR SCRATCH
set -eu
src=$1 build=$2 out=$3
rm -rf "$out"
FLAT_SPEEDS=100 VTC_BUILD_DIR=$build sh "$src/scripts/flat-impact" "$out" 2>/dev/null
awk -F, 'NR == 2 {
    ok = $1 == 100 && $2 > 318400 * 0.999 && $2 < 318400 * 1.001 &&
         $3 > 381100 * 0.999 && $3 < 381100 * 1.001 && $4 > 0.00068 && $4 < 0.00069
    print "check_flat_impact: 100 km/h: fresh " $2 " N, rounded " $3 " N, off the rail " $4 " s"
    exit !ok }' "$out/flat.csv" || { echo "check_flat_impact: FAIL: the peaks or the time off the rail" >&2; exit 1; }
command -v xmllint >/dev/null 2>&1 || { echo "check_flat_impact: no xmllint: SVG not checked" >&2; exit 77; }
xmllint --noout "$out/flat_impact.svg"
grep -q 'F_fresh_50mm' "$out/flat_impact.svg"
echo "check_flat_impact: ok"
