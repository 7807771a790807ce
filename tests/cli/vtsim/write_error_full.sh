#!/bin/sh
vtsim --length 3 --dx 0.5 > /dev/full
echo "exit $?"
vtsim --length 3 --dx 0.5 -o /dev/full
echo "exit $?"
vtsim --help > /dev/full
echo "exit $?"
vtsim --list-params > /dev/full
echo "exit $?"
