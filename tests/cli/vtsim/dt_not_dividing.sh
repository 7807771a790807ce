#!/bin/sh
# the step must divide the output interval (default 1e-4 s)
vtsim --dt 3e-6
echo "exit $?"
vtsim --dt 2e-6 --fs 3000
echo "exit $?"
# steps that divide it are used as given
vtsim --dt 2.5e-6 --list-params | grep -E '^  dt = '
vtsim --dt 5e-6 --fs 40000 --list-params | grep -E '^  dt = '
vtsim --fs 1000 --list-params | grep -E '^  dt = '
vtsim --dx 0.25 --list-params | grep -E '^  dt = '
