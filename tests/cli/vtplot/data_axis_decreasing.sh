#!/bin/sh
printf 'x_m,a_m_s2\n0,1\n1,2\n2,3\n1.5,4\n3,5\n' > in.csv
vtplot in.csv; echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,2\n1,3\n' > eq.csv
vtplot eq.csv; echo "exit $?"
