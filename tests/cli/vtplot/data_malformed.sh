#!/bin/sh
# malformed CSV: a row with too many fields, an empty file, a header only
printf 'x_m,a_m_s2\n0,1\n1,2,3\n' > in.csv
vtplot in.csv; echo "exit $?"
: > empty.csv
vtplot empty.csv; echo "exit $?"
printf 'x_m,a_m_s2\n' > hdr.csv
vtplot hdr.csv; echo "exit $?"
printf 'x_m,a_m_s2\n0,1.2.3\n' > num.csv
vtplot num.csv; echo "exit $?"
printf 'x_m\n0\n1\n' > axis.csv
vtplot axis.csv; echo "exit $?"
