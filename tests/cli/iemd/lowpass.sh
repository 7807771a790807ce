#!/bin/sh
# --lowpass F: the 0.1 1/m tone passes with the analytic zero-phase
# Butterworth gain, the 2 1/m tone is removed (interior, 0.01 m samples);
# bad values and a cut-off at or above the Nyquist frequency are usage errors
awk 'BEGIN { print "x_m,z_m"; for (i = 0; i <= 10000; i++) { x = i * 0.01
             printf "%.17g,%.17g\n", x, cos(2 * 3.141592653589793 * 0.1 * x) + 0.3 * cos(2 * 3.141592653589793 * 2 * x) } }' > two.csv
iemd --lowpass 0.5 -n 1 two.csv |
    awk -F, 'NR > 1 && $1 >= 20 && $1 <= 80 {
                 pi = 3.141592653589793; r = 0.5 * 0.01; q = 0.1 * 0.01
                 u = sin(pi * q) / cos(pi * q) / (sin(pi * r) / cos(pi * r)); g = 1 / (1 + u ^ 8)
                 d = $2 + $3 - g * cos(2 * pi * 0.1 * $1); if (d < 0) d = -d; if (d > m) m = d }
             END { print (m < 1e-4 ? "ok" : "max error " m) }'
iemd --lowpass 0 two.csv
echo "exit $?"
iemd --lowpass 1e-x two.csv
echo "exit $?"
iemd --lowpass 50 two.csv
echo "exit $?"
