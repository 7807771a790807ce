#!/bin/sh
for o in "--ends wu-huang" "--ends endpoints" "--ends mirror:1" "--ends mirror:4" "--spline natural" \
         "--plateau round" "--plateau drop" "--no-refine" "--stop sd:0.2" "--stop snumber:4" \
         "--stop fixed:10" "--stop rilling:0.1,1,0.1" "--max-sifts 20" "-m emd --ends wu-huang"; do
    iemd $o "$DATA/signals/axlebox_x_m.csv" > out.csv || echo "$o failed"
    printf "%s: " "$o"
    awk -F, -v axis=x_m -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-9 -f "$CLI_BIN/recon.awk" "$DATA/signals/axlebox_x_m.csv" out.csv
done
