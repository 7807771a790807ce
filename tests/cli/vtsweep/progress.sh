#!/bin/sh
# progress on stderr only when it is a terminal: none into a file, one
# overwritten line under script(1)'s pseudo-terminal
vtsweep --speeds 150,200 -o a.csv 2> err.txt
echo "not a terminal: $(wc -c < err.txt) bytes"
command -v script > /dev/null 2>&1 || exit 77
script -qec "vtsweep --speeds 150,200 -o b.csv" /dev/null < /dev/null > tty.txt 2>&1
tr '\r' '\n' < tty.txt | grep -c 'vtsweep: case [12]/2 (V_km_h = [12][05]0) \.\.\.'
cmp -s a.csv b.csv && echo "same table"
