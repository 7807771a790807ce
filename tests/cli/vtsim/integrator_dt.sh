#!/bin/sh
# the SUNDIALS integrators choose their own steps: --dt with them is a usage
# error, a dt_s of a parameter file is not used, and the output interval
# need not be a multiple of any step (Zhai refuses 3e-6 s against 1e-4 s)
vtsim -V | grep -q 'SUNDIALS none' && exit 77 # needs the SUNDIALS integrators
vtsim --integrator cvode --dt 1e-5
echo "exit $?"
vtsim --dt 1e-5 -s integrator=arkode
echo "exit $?"
vtsim -p "$DATA/params/seed-paper.params" --integrator cvode --list-params | grep -E '^  (dt_s|integrator) ' | awk '{ print $1, $2, $3, $4 }'
vtsim -s dt_s=3e-6 --integrator arkode --length 1 --fs 3000 --channels t_s,x_m > out.csv
echo "exit $?"
awk -F, -v dt=0.00033333333333333333 -v v=83.333333333333333 -f "$CASE_DIR/rows.awk" out.csv
vtsim --integrator cvode --length 1 --dx 0.3 --channels t_s,x_m | awk -F, 'NR > 1 { printf "%.9g,%.9g\n", $1, $2 }'
