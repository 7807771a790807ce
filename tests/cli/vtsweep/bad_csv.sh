#!/bin/sh
# malformed CSV in fit-only mode: exit 65 with file:line
printf 'V_km_h,a_max_m_s2\n150,1.7\n200,3.0x\n250,4.8\n300,6.9\n' > bad.csv
vtsweep --fit power bad.csv
echo "exit $?"
printf 'V_km_h,a_max_m_s2\n150,1.7\n200\n' > short.csv
vtsweep --fit power short.csv
echo "exit $?"
printf 'V_km_h,a_m_s2\n150,1.7\n' > nomax.csv
vtsweep --fit power - < nomax.csv
echo "exit $?"
vtsweep --fit power -x 1 -c no_such_m_s2 bad.csv
echo "exit $?"
