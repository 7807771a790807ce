#!/bin/sh
vtsim --length 1 -o no/such/dir/out.csv
echo "exit $?"
mkdir dir
vtsim --length 1 -o dir
echo "exit $?"
ls -A dir
