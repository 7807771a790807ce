#!/bin/sh
# the seed's pipeline with an ensemble: vtsim | iemd -m eemd --stats
vtsim --channels x_m,a_w1_m_s2 | iemd -m eemd --ensemble 20 -x x_m -c a_w1_m_s2 --stats > stats.csv
echo "exit $?"
head -n 1 stats.csv
# one row per IMF (floor(log2 15601) - 1 = 12) and the residue; energies add
# up to 100; the inner EMD's fixed 10 sifts are reported for every IMF
awk -F, 'NR > 1 { n++; e += $3; if ($1 != "a_w1_m_s2") bad = 1; if ($2 != 0 && $4 != 10) bad = 1 }
    END { d = e - 100; if (d < 0) d = -d; print (n == 13 && !bad && d < 1e-9) ? "ok stats rows" : "FAIL stats rows " n " energy " e }' stats.csv
