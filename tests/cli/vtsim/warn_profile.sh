#!/bin/sh
# a profile with a jump of more than 1 mm at a slope above 0.02 between
# consecutive points: one warning line, the run unchanged; a steep but
# smooth profile (1.5 mm over 0.25 m, slope 0.006) is not warned about
# (the jump 20 m ahead on 1 m knots: the natural spline's ringing from it
# is ~1e-12 m under the wheels at the start; a jump under the first metre
# rings by centimetres there and makes the start state impossible)
{ printf 'x_m,z_m\n'; i=0; while [ $i -le 20 ]; do printf '%d,0\n' $i; i=$((i + 1)); done
  printf '20.01,0.003\n21,0.003\n22,0.0005\n22.02,0\n'; } > jump.csv
vtsim -i profile:jump.csv --length 1 --dx 0.5 --channels x_m,z0_w1_m
echo "exit $?"
printf 'x_m,z_m\n0,0\n0.25,0.0015\n0.5,0.003\n' > smooth.csv
vtsim -i profile:smooth.csv --length 1 --dx 0.5 --channels x_m
echo "exit $?"
