#!/bin/sh
# one sift is not enough for the Rilling rule on this record
cp "$DATA/signals/axlebox_x_m.csv" ax.csv
iemd --max-sifts 1 "$DATA/signals/axlebox_x_m.csv" > /dev/null
echo "exit $?"
iemd --max-sifts 1 --stats "$DATA/signals/axlebox_x_m.csv" | awk -F, 'NR > 1 && $7 == 1 { hit++ } END { print (hit ? "max_sift_hit reported" : "no max_sift_hit") }'
iemd --max-sifts 1 --strict ax.csv > out.csv
echo "exit $?"
wc -c < out.csv
