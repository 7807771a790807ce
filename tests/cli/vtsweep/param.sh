#!/bin/sh
# --param KEY=LIST: the first column is the canonical key (an alias is
# accepted), speed from --speed; every row equals vtsim -s KEY=VALUE with the
# maximum, its position and the RMS computed here (an independent check of
# the sweep: "equals vtsim: ok").  The digits of the first table are
# characterisation: this program's output when blessed (--set-exact-output),
# compared so that any change shows.
vtsweep --param Kp=3e7,6e7,1.2e8 --speed 250 --channels a_w1_m_s2,F_wr1_N --from 30
echo "exit $?"
vtsweep --param Kp=3e7,6e7,1.2e8 --speed 250 --channels F_wr1_N --from 30 | sed -n 2,4p > a.txt
for k in 3e7 6e7 1.2e8; do
    vtsim -s pad_stiffness_N_m=$k --speed 250 --channels x_m,F_wr1_N |
        awk -F, -v k=$k 'NR > 1 && $1 >= 30 { n++; a = $2 < 0 ? -$2 : $2
        if (n == 1 || a > m) { m = a; x = $1 } s += $2 * $2 }
        END { printf "%.17g,%.17g,%.17g,%.17g\n", k + 0, m, x, sqrt(s / n) }'
done > b.txt
cmp -s a.txt b.txt && echo "equals vtsim: ok" || { echo "differs:"; cat a.txt b.txt; }
# a range, and an enumerated key by name
vtsweep --param runaway_m=0.5:1.5:0.25 --channels z_c_m | cut -d, -f1
