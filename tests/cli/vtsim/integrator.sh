#!/bin/sh
# the four integrators by name (--integrator or -s integrator=NAME|number);
# unknown names and numbers are usage errors
vtsim -V | grep -q 'SUNDIALS none' && exit 77 # needs the SUNDIALS integrators
for i in zhai cvode arkode arkode-dirk; do
    printf '%s ' "$i"; vtsim --integrator $i --length 1 --dx 0.5 | wc -l
done
vtsim -s integrator=cvode --list-params | grep -E '^  (integrator|dt) '
vtsim -s integrator=3 --list-params | grep -E '^  integrator '
# --integrator is applied after -s
vtsim -s integrator=cvode --integrator zhai --list-params | grep -E '^  integrator '
vtsim --integrator rk4
echo "exit $?"
vtsim --integrator ''
echo "exit $?"
vtsim -s integrator=rk4
echo "exit $?"
vtsim -s integrator=4
echo "exit $?"
vtsim -s integrator=1.5
echo "exit $?"
# a combination the SUNDIALS back end does not support: a usage error
vtsim --integrator cvode -s rail_lumped_mass=0 --length 1
echo "exit $?"
