#!/bin/sh
# the seed's case: 300 km/h, harmonic 10 m / 5 mm from 25 m to 125 m; the
# run ends 5 m after it (130 m), one row every 1e-4 s from t = 0
vtsim > out.csv
echo "exit $?"
head -n 1 out.csv
awk -F, -v dt=1e-4 -v v=83.333333333333333 -f "$CASE_DIR/rows.awk" out.csv
# 130 m / (83.33 m/s x 1e-4 s) = 15600 steps: rows 0..15600; x_m ends at 130 m
tail -n 1 out.csv | awk -F, '{ printf "last t_s %.9g x_m %.9g\n", $1, $2 }'
# row 0 is the static equilibrium: the car body sits about 0.113 m down,
# nothing accelerates (|a_w1| below 1e-8 m/s^2: rounding only)
sed -n 2p out.csv | awk -F, '{ a = $16 < 0 ? -$16 : $16
    printf "static z_c_m %.3f z_w1_m %.5f a_w1_m_s2 %s\n", $3, $12, (a < 1e-8 ? "< 1e-8" : $16) }'
