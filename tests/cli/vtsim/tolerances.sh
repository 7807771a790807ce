#!/bin/sh
# --rtol, --atol (displacements; velocities keep atol_m_s) and --max-step
# set rtol, atol_m, max_step_s; --list-params shows them
vtsim -V | grep -q 'SUNDIALS none' && exit 77 # needs the SUNDIALS integrators
vtsim --integrator cvode --rtol 1e-4 --atol 1e-8 --max-step 1e-4 --list-params |
    grep -E '^  (rtol|atol_m|atol_m_s|max_step_s|integrator) ' | grep -v ' = ' | awk '{ print $1, $4 }'
vtsim --integrator arkode -s atol_m_s=1e-5 --atol 0 --list-params |
    grep -E '^  (atol_m|atol_m_s|max_step_s) ' | awk '{ print $1, $4 }'
vtsim --integrator cvode --rtol 1e-4 --atol 1e-8 --max-step 1e-4 --length 1 --dx 0.25 --channels x_m | wc -l
vtsim --rtol 0
echo "exit $?"
vtsim --rtol -1e-6
echo "exit $?"
vtsim --rtol 0.2
echo "exit $?"
vtsim --rtol tight
echo "exit $?"
vtsim --atol -1e-9
echo "exit $?"
vtsim -s atol_m_s=-1
echo "exit $?"
vtsim --max-step -1e-4
echo "exit $?"
vtsim --max-step 2
echo "exit $?"
vtsim --rtol
echo "exit $?"
