#!/bin/sh
printf 'x_m,z_m\n0,0\n1,1.2.3\n' > nan.csv
vtsim -i profile:nan.csv
echo "exit $?"
printf 'x_m,z_m\n0,0\n1,inf\n' > inf.csv
vtsim -i profile:inf.csv
echo "exit $?"
printf 'x_m,z_m\n0,0\n,0.001\n' > empty.csv
vtsim -i profile:empty.csv
echo "exit $?"
printf 'x_m,dz_m\n0,0\n1,0\n' > column.csv
vtsim -i profile:column.csv
echo "exit $?"
printf 'x_m,z_m\n0,0\n' > one.csv
vtsim -i profile:one.csv
echo "exit $?"
printf 'x_m,z_m\n0,0\n1\n' > fields.csv
vtsim -i profile:fields.csv
echo "exit $?"
: > nothing.csv
vtsim -i profile:nothing.csv
echo "exit $?"
