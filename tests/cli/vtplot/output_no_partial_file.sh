#!/bin/sh
# a data error with -o: no file at all, or the old file kept as it was
printf 'x_m,a_m_s2\n0,1\n1,2\n2,x\n' > in.csv
vtplot -o out.svg in.csv; echo "exit $?"
ls -A
echo old > out.svg
vtplot -o out.svg in.csv; echo "exit $?"
cat out.svg
ls -A
echo "# success replaces it"
printf 'x_m,a_m_s2\n0,1\n1,2\n' > good.csv
vtplot -o out.svg good.csv; echo "exit $?"
head -n 1 out.svg
ls -A
