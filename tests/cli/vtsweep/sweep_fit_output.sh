#!/bin/sh
# the two ways of separating the tables give the same tables: -o FILE
# (fit to stdout) and --fit-output FILE (cases to stdout); the fit of two
# channels of one unit gives two rows
vtsweep --speeds 150:300:50 --channels a_w1_m_s2,a_w2_m_s2 --from 30 --fit power -o cases.csv > fit1.csv
echo "exit $?"
vtsweep --speeds 150:300:50 --channels a_w1_m_s2,a_w2_m_s2 --from 30 --fit power --fit-output fit2.csv > cases2.csv
echo "exit $?"
cmp cases.csv cases2.csv && cmp fit1.csv fit2.csv && echo "same tables both ways"
cut -d, -f1,2 fit1.csv
awk -F, 'NR > 1 { printf "%s: b = %.2f, r2 > 0.99: %s\n", $1, $5, ($10 > 0.99 ? "yes" : "no") }' fit1.csv
# channels of different units cannot share a fit table
vtsweep --speeds 150:300:50 --channels a_w1_m_s2,F_wr1_N --fit power -o c.csv 2>&1
echo "exit $?"
