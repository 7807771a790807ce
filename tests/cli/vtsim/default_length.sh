#!/bin/sh
# the run ends 5 m after the largest finite end of the irregularities
run() { vtsim --list-params "$@" | grep -E '^  run = '; }
run
run -i cosine:wavelength=1,depth=0.001,at=30
run -i harmonic:wavelength=10,depth=0.001
run -i harmonic:wavelength=10,depth=0.001,to=60 -i cosine:wavelength=2,depth=-0.001,at=40
run -i "profile:$DATA/irregularity/sample.csv"
run -s x_start_m=10
run -s x_start_m=-20 -i cosine:wavelength=1,depth=0.001,at=30
run --length 7
run -s run_length_m=50
run -s run_length_m=50 --length 8
vtsim -s x_start_m=200
echo "exit $?"
