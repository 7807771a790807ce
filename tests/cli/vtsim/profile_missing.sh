#!/bin/sh
vtsim -i profile:no-such-profile.csv
echo "exit $?"
mkdir dir
vtsim -i profile:dir
echo "exit $?"
