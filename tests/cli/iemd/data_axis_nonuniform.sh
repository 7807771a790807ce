#!/bin/sh
# the Hilbert analysis needs equally spaced samples: exit 65, the line where
# the step departs by more than 1e-6 (relative) from the first step
awk 'BEGIN { print "# a comment"; print "x_m,a_m_s2"; for (i = 0; i < 64; i++) { x = i * 0.5; if (i >= 40) x += 0.001; printf "%.17g,%.17g\n", x, sin(i) } }' > nu.csv
iemd --hilbert nu.csv > out.csv
echo "exit $?"
wc -c < out.csv
iemd --stats nu.csv
echo "exit $?"
iemd --marginal 4 -c 2 nu.csv
echo "exit $?"
# a time axis, through the standard input: the last step is 1e-5 too long
awk 'BEGIN { print "t_s,F_N"; for (i = 0; i < 32; i++) { t = i * 0.001; if (i == 31) t += 1e-8; printf "%.17g,%.17g\n", t, cos(i) } }' | iemd --hilbert
echo "exit $?"
# within 1e-6 of the first step: accepted
awk 'BEGIN { print "t_s,F_N"; for (i = 0; i < 32; i++) { t = i * 0.001; if (i == 31) t += 1e-10; printf "%.17g,%.17g\n", t, cos(i) } }' | iemd --hilbert > /dev/null
echo "exit $?"
# without Hilbert analysis the axis is only checked for increase
iemd nu.csv > /dev/null
echo "exit $?"
