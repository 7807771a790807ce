#!/bin/sh
# bad --speed-profile files: one line naming file and row, exit 65 (66: missing)
printf 'x_m,v_m_s\n0,80\n10,80\n10,70\n' > equal.csv
vtsim --speed-profile equal.csv --length 5
echo "exit $?"
printf 'x_m,v_m_s\n0,80\n10,-1\n' > negative.csv
vtsim --speed-profile negative.csv --length 5
echo "exit $?"
printf 'x_m,v_m_s\n0,80\n' > one.csv
vtsim --speed-profile one.csv --length 5
echo "exit $?"
printf 'x_m,v_m_s\n0,80\n10,nan\n' > nan.csv
vtsim --speed-profile nan.csv --length 5
echo "exit $?"
printf 'x_m,speed\n0,80\n10,80\n' > column.csv
vtsim --speed-profile column.csv --length 5
echo "exit $?"
printf 'x_m,v_m_s\n0,0\n10,80\n' > rest.csv
vtsim --speed-profile rest.csv --length 5
echo "exit $?"
vtsim --speed-profile missing.csv --length 5
echo "exit $?"
