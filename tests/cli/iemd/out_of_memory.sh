#!/bin/sh
# malloc fails under a small address-space limit: exit 71, one line
if [ -n "${VTC_EXEC_PREFIX:-}" ] || [ -n "${VTC_SANITIZED:-}" ]; then
    echo "a memory limit cannot apply under valgrind or sanitizers"
    exit 77
fi
awk 'BEGIN { print "x_m,a_m_s2"; for (i = 0; i < 3000000; i++) print i ",1" }' > big.csv
(ulimit -v 60000 && iemd big.csv > out.csv)
echo "exit $?"
wc -c < out.csv
