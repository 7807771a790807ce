#!/bin/sh
# the fit needs 4 distinct abscissae: exit 1 with one line, before the
# sweep runs (no case table written)
vtsweep --speeds 200,250,300,300 --fit power -o cases.csv
echo "exit $?"
test -e cases.csv && echo "cases.csv written" || echo "no cases.csv"
printf 'V_km_h,a_max_m_s2\n150,1.7\n200,3.0\n250,4.8\n250,4.8\n' > three.csv
vtsweep --fit power three.csv
echo "exit $?"
printf 'V_km_h,a_max_m_s2\n0,1.7\n200,3.0\n250,4.8\n300,4.8\n' > zero.csv
vtsweep --fit power zero.csv
echo "exit $?"
