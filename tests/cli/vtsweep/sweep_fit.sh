#!/bin/sh
# sweep and fit, the case table to -o and the fit table to stdout.  With
# the seed's parameter file the raw peaks over the steady window 35..115 m
# are the seed's five (1.7146 ... 9.4209 m/s^2) within 0.8 %, and rise
# like V^2.01.  Five modal-rail runs take 200 s under valgrind (passed
# there once); sweep_fit_output runs the same code on the element rail.
# Checked against independent values (silent when they hold, FAIL on stderr
# and exit 1 when not): every peak within 0.8 % of the seed paper's (measured
# -0.77 % at 350 km/h), and the fitted c V^b + d, evaluated here, through
# every peak within 0.1 % (measured 3.4e-4).  The digits of cases.csv and of
# b in the expected output are characterisation: this program's output when
# blessed (--set-exact-output), compared so that any change shows.
if [ -n "${VTC_EXEC_PREFIX:-}" ]; then exit 77; fi
vtsweep -p "$DATA/params/seed-paper.params" --speeds 150:350:50 --from 35 --to 115 --fit power -o cases.csv > fit.csv
echo "exit $?"
cat cases.csv
cut -d, -f1-2 fit.csv
awk -F, 'NR == 2 { printf "b = %.3f +- %.3f, r2 %.5f\n", $5, $6, $10 }' fit.csv
awk -F, 'NR == FNR { if (FNR == 2) { c = $3; b = $5; d = $7 }; next }
FNR > 1 {
    n++; split("1.7146 3.0499 4.7692 6.8719 9.4209", seed, " "); i = ($1 - 100) / 50
    e = $2 / seed[i] - 1; f = (c * $1 ^ b + d) / $2 - 1
    if (e > 0.008 || e < -0.008) { printf "FAIL: %s km/h: peak %s, %+.3f %% from the seed\n", $1, $2, 100 * e; bad = 1 }
    if (f > 0.001 || f < -0.001) { printf "FAIL: %s km/h: fitted curve %+.2e from the peak\n", $1, f; bad = 1 }
}
END { if (n != 5) { print "FAIL: not five cases"; bad = 1 }; exit bad }' fit.csv cases.csv >&2 || exit 1
