#!/bin/sh
# -o into a directory or a missing directory: exit 73
mkdir d
vtsweep --speeds 200 -o d
echo "exit $?"
vtsweep --speeds 200 -o no/such/file.csv
echo "exit $?"
vtsweep --speeds 150:300:50 -o c.csv --fit power --fit-output no/such/fit.csv
echo "exit $?"
