#!/bin/sh
vtsim --channels x_m,a_w1_m_s2 | iemd -x x_m -c a_w1_m_s2 --stats > stats.csv
echo "exit $?"
head -n 1 stats.csv
awk -F, 'NR > 1 { n++; if ($1 != "a_w1_m_s2") bad = 1 } END { print (n >= 2 && !bad) ? "ok stats rows" : "FAIL stats rows " n }' stats.csv
