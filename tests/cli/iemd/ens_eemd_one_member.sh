#!/bin/sh
# One member without noise is EMD with the ensemble's inner settings (classic
# EMD, 10 sifts per IMF): the same IMFs as text, the rows EMD does not reach
# are 0, and the same residue
in="$DATA/signals/axlebox_x_m.csv"
iemd -m eemd --ensemble 1 --noise 0 "$in" > ens.csv
iemd -m emd --stop fixed:10 "$in" > emd.csv
awk -F, '
FNR == 1 { file++ }
file == 1 && FNR == 1 { ne = NF; next }
file == 2 && FNR == 1 { nd = NF; next }
file == 1 { for (i = 1; i <= NF; i++) e[FNR, i] = $i; next }
{
    # emd.csv: x, K IMFs, residue; ens.csv: x, M - 1 IMFs, residue
    k = nd - 2
    for (i = 1; i <= k + 1; i++) if ($i != e[FNR, i]) { print "FAIL row " FNR " column " i; bad = 1; exit 1 }
    for (i = k + 2; i < ne; i++) if (e[FNR, i] + 0 != 0) { print "FAIL row " FNR ": IMF " i - 1 " not 0"; bad = 1; exit 1 }
    if ($nd != e[FNR, ne]) { print "FAIL row " FNR ": residue"; bad = 1; exit 1 }
    rows++
}
END { if (!bad) print "ok: " rows " rows, " nd - 2 " IMFs of EMD, " ne - 2 " rows of the ensemble" }' ens.csv emd.csv
