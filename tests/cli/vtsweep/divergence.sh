#!/bin/sh
# a case that diverges: exit 1, the rows before it are kept, the message
# names the case
vtsweep --param runaway_m=1,0.05,1 > out.csv
echo "exit $?"
cut -d, -f1 out.csv
