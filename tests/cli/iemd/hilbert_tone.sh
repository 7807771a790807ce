#!/bin/sh
# --hilbert on a pure tone (0.731 cycles/m, amplitude 1.7, 2000 samples 0.05 m
# apart): IMF 1 is the tone; its instantaneous frequency and amplitude in the
# interior (10 % off each end) within 0.5 %
awk 'BEGIN { pi = atan2(0, -1); print "x_m,a_w1_m_s2"
    for (i = 0; i < 2000; i++) printf "%.17g,%.17g\n", i * 0.05, 1.7 * cos(2 * pi * 0.731 * i * 0.05 + 0.3) }' > tone.csv
check() { # FILE AMP_COLUMN FREQ_COLUMN F0
    awk -F, -v ca="$2" -v cf="$3" -v f0="$4" '
    NR == 1 { for (i = 1; i <= NF; i++) { if ($i == ca) ia = i; if ($i == cf) jf = i }
              if (!ia || !jf) { print "FAIL: no column " ca " or " cf; exit 1 }; next }
    NR - 1 >= 200 && NR - 1 < 1800 {
        ea = $ia / 1.7 - 1; if (ea < 0) ea = -ea; if (ea > wa) wa = ea
        ef = $jf / f0 - 1; if (ef < 0) ef = -ef; if (ef > wf) wf = ef }
    END { print (wa < 0.005 && wf < 0.005) ? "ok " cf : "FAIL " cf ": amplitude " wa ", frequency " wf }' "$1"
}
iemd -m emd --hilbert tone.csv > fft.csv
echo "exit $?"
head -n 1 fft.csv
check fft.csv a_w1_imf1_amp_m_s2 a_w1_imf1_freq_1_m 0.731
# libemd's normalised Hilbert transform + direct quadrature
iemd -m emd --hilbert --hilbert-method nht tone.csv > nht.csv
echo "exit $?"
check nht.csv a_w1_imf1_amp_m_s2 a_w1_imf1_freq_1_m 0.731
# a time axis: Hz (the same samples 0.05 s apart); no unit suffix: plain tags
sed -e '1s/.*/t_s,v/' tone.csv | iemd -m emd --hilbert > t.csv
echo "exit $?"
head -n 1 t.csv
check t.csv v_imf1_amp v_imf1_freq_Hz 0.731
# an axis that is neither _m nor _s: cycles per sample
sed -e '1s/.*/k_1,F_N/' tone.csv | iemd -m emd --hilbert --float > k.csv
echo "exit $?"
head -n 1 k.csv
check k.csv F_imf1_amp_N F_imf1_freq_1 0.03655
