#!/bin/sh
# --strict with an ensemble: a member's IMF that reaches the sift cap fails
# the run (exit 1), nothing is written; without --strict it is accepted and
# --stats reports the capped count
cp "$DATA/signals/axlebox_x_m.csv" ax.csv
iemd -m eemd --ensemble 3 --max-sifts 5 --strict ax.csv > out.csv
echo "exit $?"
wc -c < out.csv
iemd -m ceemdan --ensemble 3 --max-sifts 5 --stats ax.csv | awk -F, 'NR == 2 { print "sifts " $4 }'
