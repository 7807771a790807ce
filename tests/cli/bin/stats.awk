# Recompute iemd --stats from the sample output and compare.
#   awk -F, -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v freq=zc_freq_1_m \
#       -f stats.awk INPUT.csv SAMPLES.csv STATS.csv
# Checks: the header; one row per IMF (component 1..K) then the residue
# (component 0) with K as in SAMPLES; energy percentages against sum c^2 of
# the samples (1e-6) and summing to 100 (1e-6); the zero-crossing frequency
# N_zc / (2 span); the orthogonality index sum_{j!=k} <c_j,c_k> / sum x^2,
# the same on every row.  Prints "ok COL" or a FAIL line and exits 1.
function fail(msg) { print "FAIL " col ": " msg; bad = 1; exit 1 }
function abs(v) { return v < 0 ? -v : v }
function sgn(v) { return v > 0 ? 1 : (v < 0 ? -1 : 0) }
FNR == 1 {
    file++
    if (file == 1) {
        for (i = 1; i <= NF; i++) if ($i == col) ic = i
        if (!ic) fail("input header lacks " col)
    } else if (file == 2) {
        suffix = (unit == "") ? "" : "_" unit
        K = 0
        for (i = 1; i <= NF; i++) {
            if ($i == base "_imf" (K + 1) suffix) { K++; cc[K] = i }
            if ($i == base "_res" suffix) ires = i
        }
        if (!ires) fail("samples lack the residue column")
        cc[K + 1] = ires
    } else {
        want = "column_1,component_1,energy_pct_1,sifts_1,segments_1,merged_1,max_sift_hit_1," freq ",orthogonality_1"
        if ($0 != want) fail("stats header is " $0)
    }
    next
}
file == 1 { n1++; x = $ic + 0; xx += x * x; next }
file == 2 {
    n2++
    if (n2 == 1) t0 = $1 + 0
    t1 = $1 + 0
    for (k = 1; k <= K + 1; k++) {
        v = $(cc[k]) + 0; c[k] = v
        E[k] += v * v
        s = sgn(v)
        if (s != 0) { if (last[k] != 0 && s != last[k]) zc[k]++; last[k] = s }
    }
    for (j = 1; j <= K + 1; j++) for (k = j + 1; k <= K + 1; k++) cross += c[j] * c[k]
    next
}
file == 3 && $1 == col {
    r++
    comp = (r <= K) ? r : 0
    if ($2 + 0 != comp) fail("row " r ": component " $2 ", expected " comp)
    row_pct[r] = $3 + 0
    if (r == 1) io = $9 + 0
    else if ($9 + 0 != io) fail("orthogonality differs between rows")
    if (comp > 0 && $4 + 0 < 1) fail("IMF " comp ": sifts " $4)
    if (comp > 0 && $5 + 0 < 1) fail("IMF " comp ": segments " $5)
    f[r] = $8 + 0
}
END {
    if (bad) exit 1
    if (n1 != n2) fail(n2 " sample rows for " n1 " input rows")
    if (r != K + 1) fail(r " stats rows for " K " IMFs + residue")
    tot = 0
    for (k = 1; k <= K + 1; k++) tot += E[k]
    sum = 0
    for (k = 1; k <= K + 1; k++) {
        sum += row_pct[k]
        p = 100 * E[k] / tot
        if (abs(p - row_pct[k]) > 1e-6) fail("component " k ": energy " row_pct[k] "%, recomputed " p "%")
        span = (freq == "zc_freq_1") ? n2 - 1 : t1 - t0
        fz = zc[k] / (2 * span)
        if (abs(fz - f[k]) > 1e-9 * (abs(fz) + 1e-300)) fail("component " k ": frequency " f[k] ", recomputed " fz)
    }
    if (abs(sum - 100) > 1e-6) fail("energy percentages sum to " sum)
    want_io = 2 * cross / xx
    if (abs(want_io - io) > 1e-9 * (abs(io) + 1e-12)) fail("orthogonality " io ", recomputed " want_io)
    print "ok " col
}
