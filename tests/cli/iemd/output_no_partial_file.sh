#!/bin/sh
printf 'x_m,a_m_s2\n0,1\n1,2\n2,x\n3,4\n' > in.csv
iemd -o out.csv in.csv
echo "exit $?"
ls -A
echo "# an existing output file is kept as it was"
echo old > out.csv
iemd -o out.csv in.csv
echo "exit $?"
cat out.csv
ls -A
