#!/bin/sh
# --speed-profile and --accel: usage errors, exit 64
vtsim --accel fast --length 5
echo "exit $?"
vtsim --accel nan --length 5
echo "exit $?"
printf 'x_m,v_m_s\n0,80\n10,80\n' > p.csv
vtsim --accel 1 --speed-profile p.csv --length 5
echo "exit $?"
vtsim --speed 200 --speed-profile p.csv --length 5
echo "exit $?"
vtsim --speed-profile '' --length 5
echo "exit $?"
