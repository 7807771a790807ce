#!/bin/sh
vtsim --integrator zhai --length 1 --dx 0.5 | wc -l
vtsim --integrator cvode
echo "exit $?"
vtsim --integrator arkode
echo "exit $?"
vtsim --integrator rk4
echo "exit $?"
