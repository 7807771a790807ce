#!/bin/sh
# --marginal: a tone of amplitude 2 at 3.1 cycles/m, 2000 samples 0.05 m
# apart (Nyquist 10 cycles/m): 50 bins of 0.2, the peak in the bin centred on
# 3.1; the bins add up to amplitude x length, 2 x 100 m, within 1 %.
# Every line of the expected output is an independent value, not this
# program's own number blessed by --set-exact-output: the header and the
# line count (50 bins + header) from the arguments, the peaks in the bins
# centred on the tones' frequencies 3.1 and 1.3, the integrals of the two
# channels against amplitude x length (2 x 100 and 1 x 100), the last bin
# centre 9.9 (Nyquist 10, bins of 0.2).
awk 'BEGIN { pi = atan2(0, -1); print "x_m,a_w1_m_s2,F_N"
    for (i = 0; i < 2000; i++) { x = i * 0.05; printf "%.17g,%.17g,%.17g\n", x, 2 * sin(2 * pi * 3.1 * x + 0.7), cos(2 * pi * 1.3 * x) } }' > tone.csv
iemd -m emd --marginal 50 -c a_w1_m_s2 -c F_N tone.csv > m.csv
echo "exit $?"
head -n 1 m.csv
wc -l < m.csv
awk -F, 'function abs(v) { return v < 0 ? -v : v }
NR == 1 { next }
{ s2 += $2; s3 += $3; if ($2 > p2) { p2 = $2; f2 = $1 } if ($3 > p3) { p3 = $3; f3 = $1 } last = $1 }
END {
    print "a_w1: peak at " f2 ", " (abs(s2 / 200 - 1) < 0.01 ? "integral ok" : "integral " s2)
    print "F: peak at " f3 ", " (abs(s3 / 100 - 1) < 0.01 ? "integral ok" : "integral " s3)
    print "last bin centre " last
}' m.csv
# a time axis: the frequency column is freq_Hz
sed -e '1s/.*/t_s,a_w1_m_s2,F_N/' tone.csv | iemd -m emd --marginal 4 | head -n 1
