#!/bin/sh
# A SUNDIALS failure stops the run with exit 1 and one line naming the
# integrator; the rows written until then are complete.  Zero absolute
# tolerances (a valid setting) fail at the first step, as the velocities
# start at 0 (CVODE's error weights would be infinite).
vtsim -V | grep -q 'SUNDIALS none' && exit 77 # needs the SUNDIALS integrators
vtsim --integrator cvode --atol 0 -s atol_m_s=0 --length 1 --channels t_s,F_wr1_N > out.csv
echo "exit $?"
cat out.csv
echo
