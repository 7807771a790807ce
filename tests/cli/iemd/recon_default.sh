#!/bin/sh
iemd "$DATA/signals/axlebox_x_m.csv" > out.csv
echo "exit $?"
head -n 1 out.csv
awk -F, -v axis=x_m -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-9 -f "$CLI_BIN/recon.awk" "$DATA/signals/axlebox_x_m.csv" out.csv
