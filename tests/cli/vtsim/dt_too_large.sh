#!/bin/sh
# above the stability limit of Zhai's method: refused, the message names the limit
vtsim --dt 1e-3 --fs 1000
echo "exit $?"
vtsim -s dt_s=1e-3 --fs 1000
echo "exit $?"
