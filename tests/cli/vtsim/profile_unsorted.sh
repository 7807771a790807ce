#!/bin/sh
printf 'x_m,z_m\n0,0\n1,0.001\n3,0.002\n2,0\n' > unsorted.csv
vtsim -i profile:unsorted.csv
echo "exit $?"
printf '# a comment\nz_m,x_m\n0,0\n0.001,1\n0.002,1\n' > equal.csv
vtsim -i profile:equal.csv
echo "exit $?"
