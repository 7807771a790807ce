#!/bin/sh
# --channels: exactly these columns, in the order given
vtsim --length 2 --dx 0.5 --channels a_w1_m_s2,x_m,t_s,z0_w1_m > out.csv
echo "exit $?"
head -n 1 out.csv
awk -F, 'NR > 1 { printf "x_m %.9g t_ms %.9g z0_w1_m %s\n", $2, $3 * 1000, $4 }' out.csv
