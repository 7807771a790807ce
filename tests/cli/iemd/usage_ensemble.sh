#!/bin/sh
# bad values of the ensemble options: one message, the usage, exit 64
for v in -5 0 x 1.5 "" 99999999999; do
    iemd -m eemd --ensemble "$v"
    echo "--ensemble '$v': exit $?"
done
for v in -0.1 nan inf 1e999 x "" 0x1; do
    iemd -m ceemdan --noise "$v"
    echo "--noise '$v': exit $?"
done
for v in -1 18446744073709551616 99999999999999999999 abc 1e3 "" " 1"; do
    iemd -m eemd --seed "$v"
    echo "--seed '$v': exit $?"
done
for v in x -1 1025 2.5 ""; do
    iemd -m eemd --threads "$v"
    echo "--threads '$v': exit $?"
done
