#!/bin/sh
vtsim --bogus
echo "exit $?"
vtsim -x
echo "exit $?"
vtsim --speed
echo "exit $?"
vtsim -s
echo "exit $?"
vtsim --list-params=1
echo "exit $?"
vtsim extra.csv
echo "exit $?"
vtsim --dx 1 --fs 100
echo "exit $?"
vtsim --speed fast
echo "exit $?"
vtsim --speed 0
echo "exit $?"
vtsim --length -1
echo "exit $?"
vtsim --dx 0
echo "exit $?"
vtsim --fs 1e3x
echo "exit $?"
vtsim --dt -1e-5
echo "exit $?"
vtsim -o ''
echo "exit $?"
vtsim -p ''
echo "exit $?"
