#!/bin/sh
# the columns of one panel share one unit
printf 'x_m,a_m_s2,z_m,F_N\n0,1,2,3\n1,2,3,4\n' > in.csv
vtplot -c a_m_s2,z_m in.csv; echo "exit $?"
vtplot -c 2,4 in.csv; echo "exit $?"
