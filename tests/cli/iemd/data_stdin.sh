#!/bin/sh
printf 'x_m,a_m_s2\n0,1\n1,2\n2,oops\n3,4\n' > in.csv
iemd < in.csv
echo "exit $?"
iemd - < in.csv
echo "exit $?"
: | iemd
echo "exit $?"
