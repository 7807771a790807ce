#!/bin/sh
printf 'x_m,"a_m_s2\n0,1\n1,2\n2,3\n3,4\n' > in.csv
iemd in.csv
