#!/bin/sh
mkdir out.csv
iemd -o out.csv "$DATA/signals/axlebox_x_m.csv"
echo "exit $?"
ls -A out.csv
