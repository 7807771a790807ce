#!/bin/sh
iemd -o no/such/dir/out.csv "$DATA/signals/axlebox_x_m.csv"
echo "exit $?"
ls -A
