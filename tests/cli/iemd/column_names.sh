#!/bin/sh
# no unit suffix: the tag is appended
printf 'n,v\n1,1\n2,-1\n3,2\n4,-2\n5,3\n6,-3\n7,1\n8,0\n' > in.csv
iemd -n 1 in.csv | head -n 1
# the longest suffix wins
printf 't_s,a_1_m,M_N_m,v_m_s,w_rad_s,q_1\n1,1,1,1,1,1\n2,-1,-1,-1,-1,-1\n3,2,2,2,2,2\n4,-2,-2,-2,-2,-2\n5,1,1,1,1,1\n' > u.csv
iemd -n 1 -c 2 -c 3 -c 4 -c 5 -c 6 u.csv | head -n 1
