#!/bin/sh
iemd -c 2 -c F_wr1_N "$DATA/signals/wheelset_t_s.csv" > out.csv
echo "exit $?"
head -n 1 out.csv
awk -F, -v axis=t_s -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-9 -f "$CLI_BIN/recon.awk" "$DATA/signals/wheelset_t_s.csv" out.csv
awk -F, -v axis=t_s -v col=F_wr1_N -v base=F_wr1 -v unit=N -v tol=1e-9 -f "$CLI_BIN/recon.awk" "$DATA/signals/wheelset_t_s.csv" out.csv
# the columns come out in the order of -c
iemd -c F_wr1_N -c a_w1_m_s2 "$DATA/signals/wheelset_t_s.csv" | head -n 1 | cut -d, -f1,2
# by index, by name, and the default axis and column are the same
iemd -x t_s -c a_w1_m_s2 "$DATA/signals/wheelset_t_s.csv" > a.csv
iemd -x 1 -c 2 "$DATA/signals/wheelset_t_s.csv" > b.csv
iemd "$DATA/signals/wheelset_t_s.csv" > c.csv
cmp a.csv b.csv && cmp b.csv c.csv && echo same
