#!/bin/sh
printf 'x_m,a_m_s2,a_m_s2\n0,1,1\n1,2,2\n2,3,3\n3,4,4\n' > in.csv
iemd -c a_m_s2 in.csv
