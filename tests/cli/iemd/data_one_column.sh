#!/bin/sh
printf 'x_m\n0\n1\n2\n3\n' > in.csv
iemd in.csv
