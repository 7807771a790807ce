#!/bin/sh
iemd --hilbert-method foo
echo "exit $?"
iemd --hilbert-method FFT --hilbert
echo "exit $?"
for v in 0 -3 x 1000001 ""; do
    iemd --marginal "$v"
    echo "--marginal '$v': exit $?"
done
iemd --stats --marginal 8 "$DATA/signals/axlebox_x_m.csv"
echo "exit $?"
iemd --hilbert=1
echo "exit $?"
