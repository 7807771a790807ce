#!/bin/sh
# support defects at 5 km/h (quasi-static): the rail under wheel 1 over the
# sleeper at 30.2 m sinks from 0.899 mm (intact) to 1.306 mm over a hanging
# sleeper, as much with its fastener missing, and 0.973 mm behind a
# 0.2 mm gap (the gap closes); a defect the vehicle never reaches leaves
# the run unchanged bit for bit; the default length ends 5 m past the defect
for spec in 'cosine:wavelength=1,depth=0,at=1000' 'void:at=30' 'fastener:at=30,scale=0' \
    'void:at=30,gap=0.0002'; do
    vtsim -i "$spec" -s x_start_m=28.7 --speed 5 --length 1.5 --dx 1.5 --channels x_m,z_r1_m |
        awk -F, -v s="$spec" 'NR == 3 { printf "%s: x %.4g m, z_r1 %.4g mm\n", s, $1, $2 * 1e3 }'
done
vtsim --speed 250 --length 20 --dx 0.5 > a.csv
vtsim -i harmonic:wavelength=10,depth=0.005,from=25,to=125 -i void:at=500,sleepers=5 \
    -i fastener:at=600,scale=0.1 --speed 250 --length 20 --dx 0.5 > b.csv
cmp a.csv b.csv && echo "a defect out of reach: the same run"
vtsim -i void:at=30 -s x_start_m=20 --dx 1 --channels x_m | tail -n 1
