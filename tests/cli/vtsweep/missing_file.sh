#!/bin/sh
# an input that cannot be opened: exit 66, the name in the message
vtsweep --fit power no-such.csv
echo "exit $?"
vtsweep -p no-such.params --speeds 200,300
echo "exit $?"
vtsweep --speeds 200,300 -i profile:no-such.csv
echo "exit $?"
