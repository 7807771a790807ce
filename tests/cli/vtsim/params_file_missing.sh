#!/bin/sh
vtsim -p no-such-file.params
echo "exit $?"
mkdir dir
vtsim -p dir
echo "exit $?"
