#!/bin/sh
# a constant speed profile (and --accel 0) gives the --speed run bit for bit,
# with the extra channel v_m_s; Zhai with --dx, CVODE with --fs
vtsim -V | grep -q 'SUNDIALS none' && exit 77 # needs the SUNDIALS integrators
printf 'x_m,v_m_s\n-50,83.33333333333333\n500,83.33333333333333\n' > const.csv
cols=$(vtsim --speed 300 --list-channels | awk '{ printf "%s%s", s, $1; s = "," }')
vtsim --speed 300 --length 12 --dx 0.25 > a.csv
vtsim --speed-profile const.csv --length 12 --dx 0.25 --channels "$cols" > b.csv
cmp a.csv b.csv && echo "zhai --dx: identical ($(wc -l < a.csv) lines)"
vtsim --speed 300 --accel 0 --length 12 --dx 0.25 --channels "$cols" > c.csv
cmp a.csv c.csv && echo "zhai --accel 0: identical"
vtsim --speed 300 --length 3 --fs 4000 --integrator cvode > a.csv
vtsim --speed-profile const.csv --length 3 --fs 4000 --integrator cvode --channels "$cols" > b.csv
cmp a.csv b.csv && echo "cvode --fs: identical ($(wc -l < a.csv) lines)"
vtsim --speed-profile const.csv --length 3 --fs 4000 --channels v_m_s | sort -u
