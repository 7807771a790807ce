#!/bin/sh
# harmonic (with from, to, phase) and a cosine bump add up, with
# z0 = A (1 - cos(2 pi (x - X0)/L + phase))/2; wheelset 2 runs 2 l_t = 2.5 m
# behind wheelset 1 and sees the same track
vtsim -i harmonic:wavelength=0.8,depth=0.002,from=0.5,to=2.5,phase=0.3 \
      -i cosine:wavelength=1,depth=-0.001,at=1.7 \
      --length 5 --dx 0.1 --channels x_m,z0_w1_m,z0_w2_m > out.csv
echo "exit $?"
head -n 1 out.csv
awk -F, 'function z0(x,  z) {
        z = 0
        if (x >= 0.5 && x <= 2.5) z += 0.001 * (1 - cos(2 * pi * (x - 0.5) / 0.8 + 0.3))
        if (x >= 1.7 && x <= 2.7) z += -0.0005 * (1 - cos(2 * pi * (x - 1.7) / 1))
        return z
    }
    BEGIN { pi = atan2(0, -1) }
    NR > 1 {
        d = $2 - z0($1); if (d < 0) d = -d; if (d > e) e = d
        d = $3 - z0($1 - 2.5); if (d < 0) d = -d; if (d > e) e = d
        if ($2 > 0) dip = 1; if ($2 < 0) bump = 1; n++
    }
    END { if (e > 1e-12) print "FAIL max error " e; else print "ok " n " rows"
          if (!dip || !bump) print "FAIL no dip or no bump" }' out.csv
