#!/bin/sh
# out of range and non-physical values: usage errors naming key, value and range
vtsim -s sleeper_mass_kg=-3
echo "exit $?"
vtsim -s Mc=-1
echo "exit $?"
vtsim -s pad_stiffness_N_m=0
echo "exit $?"
vtsim -s Kpz=0
echo "exit $?"
vtsim -s ballast_stiffness_N_m=-1
echo "exit $?"
vtsim -s wheel_radius_m=6
echo "exit $?"
vtsim -s Mc=1e3x
echo "exit $?"
vtsim -s Mc=nan
echo "exit $?"
vtsim -s rail_modes=1.5
echo "exit $?"
vtsim -s rail_model=2
echo "exit $?"
vtsim -s rail_model=modul
echo "exit $?"
vtsim --speed 2000
echo "exit $?"
vtsim --dt 2
echo "exit $?"
# consistent values only: the half wheelbase must be below the half bogie spacing
vtsim -s lt=10
echo "exit $?"
