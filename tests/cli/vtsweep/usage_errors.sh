#!/bin/sh
# bad options and lists: exit 64, one message, the usage and the hint, and
# nothing on stdout
for args in "--speeds 150,,200" "--speeds 300:200:10" "--speeds 150:350" \
    "--speeds 150:350:0" "--speeds 100,fast" "--speeds 0,100" "--param nokey=1,2" \
    "--param pad_stiffness_N_m" "--param pad_stiffness_N_m=6e7,-1" "--jobs 0" \
    "--jobs 2x" "--fit linear" "--speeds 150:350:50 --fit power" \
    "--fit-output f.csv" "--channels nope" "--channels a_w1_m_s2,a_w1_m_s2" \
    "--speed 300 --speeds 200,300" "--speeds 200,300 --param pad_stiffness_N_m=6e7" \
    "--from 100 --to 50" "--from 500" "-x 1 --speeds 150,200" "-c 2" "--bogus" \
    "--from" "a.csv b.csv"; do
    echo "vtsweep $args"
    # shellcheck disable=SC2086
    vtsweep $args > out.csv 2> err.txt
    echo "exit $? stdout $(wc -c < out.csv) bytes"
    head -n 1 err.txt
    sed -n '2,$p' err.txt | cut -c 1-40
done
