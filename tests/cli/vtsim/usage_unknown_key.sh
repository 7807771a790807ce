#!/bin/sh
vtsim -s foo=1
echo "exit $?"
vtsim -s mc=52000
echo "exit $?"
vtsim -s car_mass_kg
echo "exit $?"
vtsim -s =3
echo "exit $?"
vtsim -s Mc=
echo "exit $?"
