#!/bin/sh
# a measured profile: at its knots the irregularity under wheel 1 is the
# profile value (a spline through the points)
vtsim -i "profile:$DATA/irregularity/sample.csv" -s x_start_m=70 --length 5 --dx 0.25 \
    --channels x_m,z0_w1_m > out.csv
echo "exit $?"
head -n 1 out.csv
awk -F, 'FNR == 1 { f++; next }
    f == 1 { z[sprintf("%.4f", $1)] = $2; next }
    { k = sprintf("%.4f", $1); n++
      if (!(k in z)) { print "FAIL no knot at " $1; exit 1 }
      d = $2 - z[k]; if (d < 0) d = -d; if (d > e) e = d }
    END { if (n != 21) print "FAIL " n " rows"; else if (e > 1e-9) print "FAIL max error " e; else print "ok 21 knots" }' \
    "$DATA/irregularity/sample.csv" out.csv
# the same profile from the standard input
vtsim -i profile:- -s x_start_m=70 --length 5 --dx 0.25 --channels x_m,z0_w1_m \
    < "$DATA/irregularity/sample.csv" > stdin.csv
cmp out.csv stdin.csv && echo "same from stdin"
vtsim -i profile:- -i profile:- --length 1
echo "exit $?"
