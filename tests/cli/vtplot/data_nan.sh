#!/bin/sh
# non-finite values in the axis and in a plotted column
printf 'x_m,a_m_s2\n0,1\nNaN,2\n2,3\n' > axis.csv
vtplot axis.csv; echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,inf\n2,3\n' > col.csv
vtplot col.csv; echo "exit $?"
printf 'x_m,a_m_s2,b_m_s2\n0,1,2\n1,,3\n' > empty.csv
vtplot -c a_m_s2 empty.csv; echo "exit $?"
echo "# a column that is not plotted is not parsed"
printf 'x_m,a_m_s2,b_m_s2\n0,1,x\n1,2,y\n' > other.csv
vtplot -c a_m_s2 other.csv > out.svg; echo "exit $?"
