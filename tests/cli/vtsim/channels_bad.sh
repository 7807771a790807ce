#!/bin/sh
vtsim --channels x_m,z0_1_m
echo "exit $?"
vtsim --channels x_m,,t_s
echo "exit $?"
vtsim --channels x_m,t_s,x_m
echo "exit $?"
vtsim --channels ''
echo "exit $?"
