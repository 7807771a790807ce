#!/bin/sh
# Each case row equals what vtsim prints with the same settings: the max
# of |column| over the window, its x_m (first occurrence) and the RMS,
# recomputed with awk from vtsim's rows, agree to the last bit (%.17g).
set -e
vtsweep --speeds 150,250,350 --channels a_w1_m_s2,F_wr2_N --from 30 --to 120 > sweep.csv
head -n 1 sweep.csv
for v in 150 250 350; do
    vtsim --speed $v --channels x_m,a_w1_m_s2,F_wr2_N > sim.csv
    awk -F, -v V=$v '
    NR == 1 { next }
    $1 >= 30 && $1 <= 120 {
        n++
        for (j = 2; j <= 3; j++) {
            a = $j < 0 ? -$j : $j
            if (!(j in m) || a > m[j]) { m[j] = a; xm[j] = $1 }
            s[j] += $j * $j
        }
    }
    END {
        line = sprintf("%.17g", V)
        for (j = 2; j <= 3; j++)
            line = line sprintf(",%.17g,%.17g,%.17g", m[j], xm[j], sqrt(s[j] / n))
        print line
    }' sim.csv > want.txt
    got=$(grep "^$v," sweep.csv)
    if [ "$got" = "$(cat want.txt)" ]; then
        echo "$v km/h: ok"
    else
        echo "$v km/h: differs"; echo " vtsweep $got"; echo " vtsim   $(cat want.txt)"
    fi
done
# the whole run (no window) too, for one speed
vtsweep --speeds 200 | sed -n 2p > a.txt
vtsim --speed 200 --channels x_m,a_w1_m_s2 | awk -F, 'NR > 1 { n++; a = $2 < 0 ? -$2 : $2
    if (n == 1 || a > m) { m = a; x = $1 } s += $2 * $2 }
    END { printf "200,%.17g,%.17g,%.17g\n", m, x, sqrt(s / n) }' > b.txt
cmp -s a.txt b.txt && echo "200 km/h whole run: ok" || { echo "differs:"; cat a.txt b.txt; }
