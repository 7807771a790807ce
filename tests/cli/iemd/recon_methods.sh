#!/bin/sh
for m in iemd iemd-env emd pyemd; do
    iemd -m $m "$DATA/signals/axlebox_x_m.csv" > $m.csv || echo "-m $m failed"
    printf "%s: " $m
    awk -F, -v axis=x_m -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-9 -f "$CLI_BIN/recon.awk" "$DATA/signals/axlebox_x_m.csv" $m.csv
done
