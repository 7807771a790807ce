#!/bin/sh
# -o is a stream, the fit table is written whole: when case 3 diverges the
# case table keeps the rows before it, and an existing --fit-output file
# is left as it was, with no temporary file beside it
echo old > fit.csv
vtsweep --param runaway_m=1,2,0.05,3 --fit power -o cases.csv --fit-output fit.csv 2> /dev/null
echo "exit $?"
cut -d, -f1 cases.csv
cat fit.csv
ls -A
# a sweep that succeeds replaces it
vtsweep --speeds 150:300:50 --length 40 --fit power -o cases.csv --fit-output fit.csv
echo "exit $?"
cut -d, -f1,2 fit.csv
ls -A
