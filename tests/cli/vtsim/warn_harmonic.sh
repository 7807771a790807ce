#!/bin/sh
# a windowed harmonic that ends mid-period: one warning line with the step
# and the nearest whole-period end; the run and its output are unchanged
vtsim -i harmonic:wavelength=12,depth=0.005,from=25,to=125 --length 2 --dx 1 \
      --channels x_m,z0_w1_m
echo "exit $?"
# whole periods and a phase that starts off zero
vtsim -i harmonic:wavelength=12,depth=0.005,from=25,to=121 --length 2 --dx 1 --channels x_m
echo "exit $?"
vtsim -i harmonic:wavelength=10,depth=0.002,to=95,phase=1 --length 2 --dx 1 --channels x_m
echo "exit $?"
