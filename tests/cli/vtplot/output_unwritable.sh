#!/bin/sh
# -o to a path that cannot be created: exit 73, nothing created, no stdout
printf 'x_m,a_m_s2\n0,1\n1,2\n' > in.csv
vtplot -o no/such/dir/out.svg in.csv; echo "exit $?"
mkdir d
vtplot -o d in.csv; echo "exit $?"
touch f
vtplot -o f/out.svg in.csv; echo "exit $?"
ls -A
ls -A d
