#!/bin/sh
: > plain
iemd -o plain/out.csv "$DATA/signals/axlebox_x_m.csv"
echo "exit $?"
ls -A
