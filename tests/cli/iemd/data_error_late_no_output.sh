#!/bin/sh
# a bad field in the last row: nothing at all may reach stdout
cp "$DATA/signals/axlebox_x_m.csv" in.csv
echo "100.00,bad" >> in.csv
iemd in.csv > out.csv
echo "exit $?"
wc -c < out.csv
