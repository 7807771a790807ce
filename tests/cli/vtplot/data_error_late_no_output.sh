#!/bin/sh
# a bad field in the last row: nothing at all may reach stdout
cp "$DATA/signals/axlebox_x_m.csv" in.csv
echo "100.00,bad" >> in.csv
vtplot in.csv > out.svg
echo "exit $?"
wc -c < out.svg
