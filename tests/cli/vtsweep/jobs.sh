#!/bin/sh
# --jobs N: the same bytes for any N, rows in case order
vtsweep --speeds 150:300:50 --channels a_w1_m_s2,z_c_m --jobs 1 > j1.csv
vtsweep --speeds 150:300:50 --channels a_w1_m_s2,z_c_m --jobs 2 > j2.csv
vtsweep --speeds 150:300:50 --channels a_w1_m_s2,z_c_m --jobs 5 > j5.csv
cmp j1.csv j2.csv && echo "jobs 2: identical"
cmp j1.csv j5.csv && echo "jobs 5: identical"
cut -d, -f1 j1.csv | tr '\n' ' '; echo
wc -l < j1.csv
