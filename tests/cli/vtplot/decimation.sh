#!/bin/sh
# 30000 rows x 10 columns: polylines decimated per pixel column keep the
# SVG small and keep every column's extremes (the highest and the lowest
# point of panel 1 lie on the top and the bottom edge of its frame: the
# data span exactly [-1, 1], a nice tick range)
. "$CASE_DIR/xml.inc"
need_xmllint
awk 'BEGIN {
    printf "x_m"; for (c = 1; c <= 10; c++) printf ",c%d_m_s2", c; print ""
    for (i = 0; i < 30000; i++) {
        printf "%.2f", i * 0.01
        for (c = 1; c <= 10; c++) {
            v = 0.9 * sin(i * 0.0137 * c)
            if (c == 1 && i == 12345) v = 1
            if (c == 1 && i == 23456) v = -1
            printf ",%.6f", v
        }
        print ""
    }
}' > big.csv
vtplot -c c1_m_s2 -c 2,3,4,5,6,7,8,9,10,11 big.csv > big.svg; echo "exit $?"
xmllint --noout big.svg && echo well-formed
size=$(wc -c < big.svg)
[ "$size" -lt 1000000 ] && echo "size below 1 MB"
p='//*[local-name()="g"][@id="panel-1"]'
xp big.svg "string($p/*[@class=\"series\"]/@points)" | tr ' ' '\n' |
    awk -F, 'NF == 2 { n++; y = $2 + 0; if (n == 1 || y < lo) lo = y; if (n == 1 || y > hi) hi = y }
         END { printf "y from %.2f to %.2f\n", lo, hi; print n > "npoints" }'
top=$(xp big.svg "string($p/*[@class=\"frame\"]/@y)")
height=$(xp big.svg "string($p/*[@class=\"frame\"]/@height)")
awk -v t="$top" -v h="$height" 'BEGIN { printf "frame from %.2f to %.2f\n", t, t + h }'
n=$(cat npoints)
[ "$n" -lt 4000 ] && [ "$n" -gt 1000 ] && echo "points per series: between 1000 and 4000"
