#!/bin/sh
iemd --float "$DATA/signals/axlebox_x_m.csv" > out.csv
echo "exit $?"
awk -F, -v axis=x_m -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-5 -f "$CLI_BIN/recon.awk" "$DATA/signals/axlebox_x_m.csv" out.csv
# single-precision values are written with 9 significant digits at most
sed 1d out.csv | tr , "\n" | sed 1~1d | awk '{ s = $0; sub(/^-/, "", s); sub(/e.*/, "", s); gsub(/[.]/, "", s); sub(/^0+/, "", s); if (length(s) > 9) bad++ } END { print (bad ? "too many digits" : "9 digits") }'
iemd --float -m emd -c 2 -c 3 "$DATA/signals/wheelset_t_s.csv" > ws.csv
awk -F, -v axis=t_s -v col=F_wr1_N -v base=F_wr1 -v unit=N -v tol=1e-5 -f "$CLI_BIN/recon.awk" "$DATA/signals/wheelset_t_s.csv" ws.csv
