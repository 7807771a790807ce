#!/bin/sh
# vtsim's --speed-profile and --accel are refused with a usage error: a sweep
# runs each case at a constant speed
for args in "--speeds 150,200 --accel 1" "--speeds 150,200 --speed-profile p.csv"; do
    echo "vtsweep $args"
    # shellcheck disable=SC2086
    vtsweep $args > out.csv 2> err.txt
    echo "exit $? stdout $(wc -c < out.csv) bytes"
    head -n 1 err.txt
done
