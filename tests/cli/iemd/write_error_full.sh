#!/bin/sh
iemd "$DATA/signals/axlebox_x_m.csv" > /dev/full
echo "exit $?"
iemd -o /dev/full "$DATA/signals/axlebox_x_m.csv"
echo "exit $?"
iemd --stats "$DATA/signals/axlebox_x_m.csv" > /dev/full
echo "exit $?"
iemd --help > /dev/full
echo "exit $?"
