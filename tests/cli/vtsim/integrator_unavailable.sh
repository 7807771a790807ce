#!/bin/sh
# a libvtc built without SUNDIALS (VTC_WITH_SUNDIALS=OFF): the SUNDIALS
# integrators are usage errors; skipped when they are built in
vtsim -V | grep -q 'SUNDIALS none' || exit 77
vtsim --integrator cvode --length 1
echo "exit $?"
vtsim -s integrator=arkode-dirk --length 1
echo "exit $?"
vtsim --integrator zhai --length 1 --dx 0.5 | wc -l
