#!/bin/sh
# --speed is km/h; it is applied after -p and -s
vtsim --speed 100 --list-params | grep -E '^  speed_m_s ' | awk '{ print $1, $4 }'
vtsim --speed 36 -s speed_m_s=20 --list-params | grep -E '^  speed_m_s ' | awk '{ print $1, $4 }'
vtsim -s v=20 --list-params | grep -E '^  speed_m_s ' | awk '{ print $1, $4 }'
# --dx is per metre travelled: 0.5 m at 36 km/h = 0.05 s
vtsim --speed 36 --dx 0.5 --length 2 --channels t_s,x_m | awk -F, 'NR == 1 { print; next } { printf "%.9g,%.9g\n", $1, $2 }'
