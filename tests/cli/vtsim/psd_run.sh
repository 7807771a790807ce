#!/bin/sh
# a random profile shows in the z0 channels: wheelset 4 (20.5 m behind,
# to 1e-12 m: its position is summed differently)
# sees what wheelset 1 saw; a window (from, to) with ramps gives zero
# outside and the whole-track values inside away from the ramps; seeds
# differ; the same seed gives the same values for every run length; a
# table in 1/m (the TB/T 3352 law) runs, scaled to an rms of 2 mm
vtsim -i psd:spectrum=german-low,seed=5 --length 60 --dx 0.5 \
      --channels x_m,z0_w1_m,z0_w4_m > whole.csv
echo "exit $?"
vtsim -i psd:spectrum=german-low,seed=5 --length 30 --dx 0.5 \
      --channels x_m,z0_w1_m,z0_w4_m > short.csv
echo "exit $?"
vtsim -i psd:spectrum=german-low,seed=5,from=10,to=50,taper=5 --length 60 --dx 0.5 \
      --channels x_m,z0_w1_m > window.csv
echo "exit $?"
vtsim -i psd:spectrum=german-low,seed=6 --length 60 --dx 0.5 --channels x_m,z0_w1_m > other.csv
awk -F, 'FNR == 1 { f++ } FNR > 1 && f == 1 { w1[$1] = $2; w4[$1] = $3; n++; r1[n] = $2; r4[n] = $3 }
    FNR > 1 && f == 2 { if ($2 != w1[$1] || $3 != w4[$1]) bad = "short run differs" }
    FNR > 1 && f == 3 {
        if ($1 < 10 || $1 > 50) { if ($2 != 0) bad = "nonzero outside the window" }
        else if ($1 >= 15 && $1 <= 45) { if ($2 != w1[$1]) bad = "window differs inside" } }
    FNR > 1 && f == 4 { if ($2 == w1[$1]) same++ }
    END { for (i = 42; i <= n; i++) { m++; d = r4[i] - r1[i - 41]; if (d > 1e-12 || d < -1e-12) bad = "w4 != w1 20.5 m (41 rows) before" }
          if (m < 70) bad = "only " m " rows to compare w4 with w1"
          if (same > 2) bad = "seeds 5 and 6 agree at " same " points"
          print (bad == "" ? "ok " n " rows" : "FAIL " bad) }' whole.csv short.csv window.csv other.csv
awk 'BEGIN { print "f_1_m,S_m2_1_m"
    split("1.0544e-5 3.5588e-3 1.9784e-2 3.9488e-4", A, " "); split("3.3891 1.9271 1.3643 3.4516", n, " ")
    split("0.0187 0.0474 0.1533", b, " ")
    for (i = 0; i <= 400; i++) { f = 0.005 * exp(i / 400 * log(100)); s = 1
        for (j = 1; j <= 3; j++) if (f >= b[j]) s = j + 1
        printf "%.10g,%.10g\n", f, 1e-6 * A[s] * f ^ -n[s] } }' > china.csv
vtsim -i psd:spectrum=table:china.csv,rms=0.002 --length 2 --dx 0.5 --channels x_m,z0_w1_m > t.csv
echo "exit $?"
awk -F, 'NR > 1 { if ($2 != 0) nz++; if ($2 > 0.02 || $2 < -0.02) big++ }
    END { print (nz == 5 && !big ? "ok table" : "FAIL table " nz " " big) }' t.csv
