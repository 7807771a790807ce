#!/bin/sh
# The first nine --stats columns keep their meaning; the columns after them
# (Hilbert frequency statistics, end effect, emd.m's orthogonality index) are
# checked by stats_hilbert.sh.  stats.awk reads the first nine.
iemd "$DATA/signals/axlebox_x_m.csv" > samples.csv
iemd --stats "$DATA/signals/axlebox_x_m.csv" > full.csv
echo "exit $?"
cut -d, -f1-9 full.csv > stats.csv
head -n 1 stats.csv
awk -F, -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v freq=zc_freq_1_m -f "$CLI_BIN/stats.awk" "$DATA/signals/axlebox_x_m.csv" samples.csv stats.csv
# time axis: Hz; two columns, one block of rows each
iemd -c 2 -c 3 "$DATA/signals/wheelset_t_s.csv" > ws.csv
iemd --stats -c 2 -c 3 "$DATA/signals/wheelset_t_s.csv" | cut -d, -f1-9 > wss.csv
head -n 1 wss.csv
awk -F, -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v freq=zc_freq_Hz -f "$CLI_BIN/stats.awk" "$DATA/signals/wheelset_t_s.csv" ws.csv wss.csv
awk -F, -v col=F_wr1_N -v base=F_wr1 -v unit=N -v freq=zc_freq_Hz -f "$CLI_BIN/stats.awk" "$DATA/signals/wheelset_t_s.csv" ws.csv wss.csv
# another axis unit: cycles per sample
awk -F, 'NR == 1 { print "k_1," $2; next } { print NR - 1 "," $2 }' "$DATA/signals/axlebox_x_m.csv" > k.csv
iemd k.csv > ks.csv
iemd --stats k.csv | cut -d, -f1-9 > kss.csv
head -n 1 kss.csv
awk -F, -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v freq=zc_freq_1 -f "$CLI_BIN/stats.awk" k.csv ks.csv kss.csv
# --float stats
iemd --float "$DATA/signals/axlebox_x_m.csv" > fs.csv
iemd --float --stats "$DATA/signals/axlebox_x_m.csv" | cut -d, -f1-9 > fss.csv
awk -F, -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v freq=zc_freq_1_m -f "$CLI_BIN/stats.awk" "$DATA/signals/axlebox_x_m.csv" fs.csv fss.csv
