#!/bin/sh
printf 'x_m,a_m_s2\n0,1\n0.5,2\n0.5,3\n1,4\n' > in.csv
iemd in.csv
