#!/bin/sh
# CEEMDAN reconstructs the input exactly (to rounding): IMFs + residue = x
iemd -m ceemdan --ensemble 5 --noise 0.1 --seed 3 -c 2 -c 3 "$DATA/signals/wheelset_t_s.csv" > out.csv
echo "exit $?"
awk -F, -v axis=t_s -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-9 -f "$CLI_BIN/recon.awk" "$DATA/signals/wheelset_t_s.csv" out.csv
awk -F, -v axis=t_s -v col=F_wr1_N -v base=F_wr1 -v unit=N -v tol=1e-9 -f "$CLI_BIN/recon.awk" "$DATA/signals/wheelset_t_s.csv" out.csv
# -n 3: three IMFs and the residue; single precision
iemd -m ceemdan --ensemble 4 -n 3 --float "$DATA/signals/axlebox_x_m.csv" > f.csv
echo "exit $?"
head -n 1 f.csv
awk -F, -v axis=x_m -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-5 -f "$CLI_BIN/recon.awk" "$DATA/signals/axlebox_x_m.csv" f.csv
