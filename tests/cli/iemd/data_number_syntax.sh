#!/bin/sh
printf 'x_m,a_m_s2\n0,1\n1, 2\n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,2 \n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,0x10\n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,1e\n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,+\n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,.\n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,1,5\n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,"2"\n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,2m\n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,1e+\n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,--1\n2,3\n3,4\n' > in.csv
iemd in.csv
echo "exit $?"
exit 0
iemd in.csv
