#!/bin/sh
# a windowed random profile with taper=0 starts and ends with steps: one
# warning line each; with the default ramps there is none
vtsim -i psd:spectrum=german-low,from=10,to=200,taper=0 --length 1 --dx 1 --channels x_m
echo "exit $?"
vtsim -i psd:spectrum=german-low,from=10,to=200 --length 1 --dx 1 --channels x_m
echo "exit $?"
