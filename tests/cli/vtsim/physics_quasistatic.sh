#!/bin/sh
# a long wave at low speed is followed quasi-statically: the wheelset moves
# with the irregularity under it (within 1 % of the 8 mm depth)
vtsim -i harmonic:wavelength=40,depth=0.008,from=25,to=145 --speed 100 \
    --channels x_m,z_w1_m,z0_w1_m --dx 0.5 --length 106 > out.csv
echo "exit $?"
awk -F, 'NR == 2 { z00 = $2 }
    NR > 1 && $1 >= 65 && $1 <= 105 { d = ($2 - z00) - $3; if (d < 0) d = -d; if (d > e) e = d; n++
        if ($3 > zmax) zmax = $3 }
    END { if (n != 81) print "FAIL " n " rows in [65, 105]"
          else if (zmax < 0.0079) print "FAIL z0 peak " zmax
          else if (e > 0.01 * 0.008) printf "FAIL max |dz_w1 - z0| = %g m\n", e
          else print "ok wheelset 1 follows the irregularity within 1 %" }' out.csv
