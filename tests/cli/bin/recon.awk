# Check that the IMFs and the residue written by iemd add up to the input.
#   awk -F, -v axis=x_m -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-9 \
#       -f recon.awk INPUT.csv OUTPUT.csv
# tol is relative to max|input|.  The axis must be copied exactly.  Prints
# "ok COL" or a FAIL line (and exits 1).  Independent of libemd and of the
# apps' CSV code on purpose.
function fail(msg) { print "FAIL " col ": " msg; bad = 1; exit 1 }
FNR == 1 {
    file++
    if (file == 1) {
        for (i = 1; i <= NF; i++) { if ($i == axis) ia = i; if ($i == col) ic = i }
        if (!ia || !ic) fail("input header lacks " axis " or " col)
    } else {
        suffix = (unit == "") ? "" : "_" unit
        nimf = 0; ires = 0; oa = 0
        for (i = 1; i <= NF; i++) {
            if ($i == axis) oa = i
            if ($i == base "_res" suffix) ires = i
            else if (index($i, base "_imf") == 1) {
                k = substr($i, length(base "_imf") + 1)
                if (suffix != "") {
                    if (substr(k, length(k) - length(suffix) + 1) != suffix) continue
                    k = substr(k, 1, length(k) - length(suffix))
                }
                if (k !~ /^[0-9]+$/) continue
                if (k + 0 != nimf + 1) fail("IMF columns out of order at " $i)
                nimf++; imfcol[nimf] = i
            }
        }
        if (oa != 1) fail("output does not start with the axis " axis)
        if (!ires) fail("no residue column " base "_res" suffix)
        if (ires != imfcol[nimf] + 1 && nimf > 0) fail("residue does not follow the last IMF")
    }
    next
}
file == 1 { n++; x[n] = $ic + 0; t[n] = $ia; a = x[n] < 0 ? -x[n] : x[n]; if (a > xmax) xmax = a; next }
file == 2 {
    m++
    if ($oa + 0 != t[m] + 0) fail("axis differs at row " m ": " $oa " vs " t[m])
    s = 0
    for (k = 1; k <= nimf; k++) s += $(imfcol[k])
    s += $ires
    e = s - x[m]; if (e < 0) e = -e
    if (e > emax) emax = e
}
END {
    if (bad) exit 1
    if (m != n) { print "FAIL " col ": " m " output rows for " n " input rows"; exit 1 }
    if (n == 0) { print "FAIL " col ": no rows"; exit 1 }
    if (emax > tol * xmax) { printf "FAIL %s: max |sum - x| = %g > %g\n", col, emax, tol * xmax; exit 1 }
    print "ok " col
}
