#!/bin/sh
# a rounded flat on wheelset 2 (default depth L^2/(16R) = 1.366 mm): under
# wheel 2 only, every 2 pi R = 2.8746 m of travel from pi R = 1.4373 m
# (the default angle); the track irregularity and the other wheels see
# nothing; the impact lifts the force well above the static 78.48 kN
vtsim -i flat:wheelset=2,length=0.1,shape=rounded --speed 100 --length 6 --dx 0.005 \
    --channels x_m,z0_w1_m,z0_w2_m,z0_w3_m,z0_w4_m,F_wr2_N > out.csv
echo "exit $?"
awk -F, 'NR > 1 { if ($2 != 0 || $4 != 0 || $5 != 0) other++
        if ($3 > zmax) zmax = $3
        if ($3 > 0) { if (!on) { n++; start[n] = $1 }; on = 1; last[n] = $1 } else on = 0
        if ($6 > F) F = $6 }
    END { if (other) print "FAIL the flat seen by another wheel"
          printf "passages %d\n", n
          for (i = 1; i <= n; i++) printf "centre %.3f m\n", (start[i] + last[i]) / 2
          printf "z0 peak %.4g mm\n", zmax * 1e3
          if (F > 2 * 78480) print "impact above twice the static load"; else print "FAIL peak " F }' out.csv
# the fresh default (chord depth ~ L^2/(8R)) and a given depth, at angle 0
# (the middle under the wheel at t = 0: the static state stands on it)
vtsim -i flat:wheelset=1,length=0.06,angle=0 --length 0.5 --dx 0.01 --channels x_m,z0_w1_m |
    sed -n 2p
vtsim -i flat:wheelset=1,length=0.06,depth=0.002,angle=0 --length 0.5 --dx 0.01 \
    --channels x_m,z0_w1_m | sed -n 2p
