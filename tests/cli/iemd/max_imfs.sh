#!/bin/sh
iemd -n 2 "$DATA/signals/axlebox_x_m.csv" > out.csv
head -n 1 out.csv
awk -F, -v axis=x_m -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-9 -f "$CLI_BIN/recon.awk" "$DATA/signals/axlebox_x_m.csv" out.csv
iemd -n 1 --stats "$DATA/signals/axlebox_x_m.csv" | cut -d, -f1,2
