#!/bin/sh
# EEMD and CEEMDAN: the output does not depend on --threads (bit for bit, as
# text with %.17g), and the same seed gives the same output
in="$DATA/signals/axlebox_x_m.csv"
for m in eemd ceemdan; do
    iemd -m $m --ensemble 6 --threads 1 "$in" > t1.csv || echo "$m --threads 1 failed"
    iemd -m $m --ensemble 6 --threads 3 "$in" > t3.csv || echo "$m --threads 3 failed"
    iemd -m $m --ensemble 6 --threads 0 "$in" > t0.csv || echo "$m --threads 0 failed"
    iemd -m $m --ensemble 6 --threads 64 "$in" > t64.csv || echo "$m --threads 64 failed"
    cmp -s t1.csv t3.csv && cmp -s t1.csv t0.csv && cmp -s t1.csv t64.csv && echo "$m: threads 1, 3, 0, 64 identical"
    iemd -m $m --ensemble 6 --seed 7 "$in" > s7.csv
    iemd -m $m --ensemble 6 --seed 7 --threads 2 "$in" > s7b.csv
    cmp -s s7.csv s7b.csv && echo "$m: seed 7 reproducible"
    cmp -s s7.csv t1.csv || echo "$m: seed 7 differs from seed 0"
done
# M = floor(log2 2000) = 10 rows: 9 IMFs and the residue
head -n 1 t1.csv
