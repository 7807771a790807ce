#!/bin/sh
# --stats on two tones, 1 sin(2 pi 2.1 x) + 0.5 sin(2 pi 0.3 x + 1), 2000
# samples 0.05 m apart: classic EMD separates them; the energy shares are
# 80 % and 20 % (within 0.5 points), the amplitude-weighted mean
# instantaneous frequencies 2.1 and 0.3 cycles/m (within 0.5 %), inside
# their [min, max]; end-effect ratios near 1; both orthogonality indices small
awk 'BEGIN { pi = atan2(0, -1); print "x_m,a_w1_m_s2"
    for (i = 0; i < 2000; i++) { x = i * 0.05; printf "%.17g,%.17g\n", x, sin(2 * pi * 2.1 * x) + 0.5 * sin(2 * pi * 0.3 * x + 1) } }' > two.csv
iemd -m emd --stats two.csv > s.csv
echo "exit $?"
head -n 1 s.csv
awk -F, 'function abs(v) { return v < 0 ? -v : v }
NR == 1 { next }
$2 == 1 || $2 == 2 {
    want_e = ($2 == 1) ? 80 : 20; want_f = ($2 == 1) ? 2.1 : 0.3
    ok = abs($3 - want_e) < 0.5 && abs($10 / want_f - 1) < 0.005 && $11 <= $10 && $10 <= $12 \
         && abs($13 - 1) < 0.1 && abs($14 - 1) < 0.1
    print "IMF " $2 ": " (ok ? "ok" : "FAIL " $0)
}
$2 == 0 { print "residue: " ($10 == 0 && $11 == 0 && $12 == 0 && $13 == 0 && $14 == 0 ? "ok, Hilbert columns 0" : "FAIL " $0) }
{ if (abs($9) > 0.01 || $15 < 0 || $15 > 0.01) print "FAIL orthogonality " $9 " " $15 }' s.csv
# the Hilbert method applies to --stats too; a time axis names the columns _Hz
sed -e '1s/.*/t_s,a_w1_m_s2/' two.csv | iemd -m emd --stats --hilbert-method nht > n.csv
echo "exit $?"
head -n 1 n.csv
awk -F, 'function abs(v) { return v < 0 ? -v : v }
$2 == 1 || $2 == 2 { want_f = ($2 == 1) ? 2.1 : 0.3; print "nht IMF " $2 ": " (abs($10 / want_f - 1) < 0.01 ? "ok" : "FAIL " $10) }' n.csv
# an ensemble: 10 sifts per IMF from the inner EMD, no segments or merges
iemd -m ceemdan --ensemble 4 --stats two.csv | awk -F, 'NR > 1 && $2 > 0 && ($4 != 10 || $5 != 1 || $6 != 0 || $7 != 0) { bad = 1 } END { print bad ? "FAIL ensemble sifts" : "ensemble: 10 sifts per IMF" }'
