#!/bin/sh
printf 'x_m,a_m_s2,b_m_s2\n0,1,2\n1,2,3\n' > in.csv
vtplot -c a_m_s2,z_m in.csv; echo "exit $?"
vtplot -c 4 in.csv; echo "exit $?"
vtplot -x t_s in.csv; echo "exit $?"
vtplot --each 'z*' in.csv; echo "exit $?"
vtplot --spectrum a in.csv; echo "exit $?"
