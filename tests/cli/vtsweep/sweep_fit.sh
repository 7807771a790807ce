#!/bin/sh
# sweep and fit: the case table to -o, the fit table to stdout; and to
# --fit-output with the cases on stdout.  With the seed's parameter file
# the raw peaks over the steady window 35..115 m are the seed's five
# (1.7146 ... 9.4209) within 0.8 %, and rise like V^2.01.
vtsweep -p "$DATA/params/seed-paper.params" --speeds 150:350:50 --from 35 --to 115 --fit power -o cases.csv > fit1.csv
echo "exit $?"
vtsweep -p "$DATA/params/seed-paper.params" --speeds 150:350:50 --from 35 --to 115 --fit power --fit-output fit2.csv > cases2.csv
echo "exit $?"
cmp cases.csv cases2.csv && cmp fit1.csv fit2.csv && echo "same tables both ways"
cat cases.csv
cut -d, -f1-2 fit1.csv
awk -F, 'NR == 2 { printf "b = %.3f +- %.3f, r2 %.5f\n", $5, $6, $10 }' fit1.csv
