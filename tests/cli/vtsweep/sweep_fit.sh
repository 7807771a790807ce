#!/bin/sh
# sweep and fit, the case table to -o and the fit table to stdout.  With
# the seed's parameter file the raw peaks over the steady window 35..115 m
# are the seed's five (1.7146 ... 9.4209 m/s^2) within 0.8 %, and rise
# like V^2.01.  Five modal-rail runs take 200 s under valgrind (passed
# there once); sweep_fit_output runs the same code on the element rail.
if [ -n "${VTC_EXEC_PREFIX:-}" ]; then exit 77; fi
vtsweep -p "$DATA/params/seed-paper.params" --speeds 150:350:50 --from 35 --to 115 --fit power -o cases.csv > fit.csv
echo "exit $?"
cat cases.csv
cut -d, -f1-2 fit.csv
awk -F, 'NR == 2 { printf "b = %.3f +- %.3f, r2 %.5f\n", $5, $6, $10 }' fit.csv
