#!/bin/sh
iemd --block 3 in.csv
echo "exit $?"
iemd --block x in.csv
echo "exit $?"
iemd --overlap 4 in.csv
echo "exit $?"
iemd --block 100 --overlap 51 in.csv
echo "exit $?"
iemd --block 100 --overlap -1 in.csv
echo "exit $?"
iemd -m eemd --block 100 in.csv
echo "exit $?"
