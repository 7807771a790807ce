#!/bin/sh
# --fmax also sets the range of frequency curve panels (0 .. F, clipped);
# other panels keep the range of their values
. "$CASE_DIR/xml.inc"
need_xmllint
iemd -m iemd-efm -n 2 --hilbert "$DATA/signals/axlebox_x_m.csv" > hht.csv; echo "iemd exit $?"
vtplot --fmax 0.5 -c a_w1_imf1_m_s2 -c a_w1_imf1_freq_1_m hht.csv > out.svg; echo "exit $?"
xmllint --noout out.svg && echo well-formed
for k in 1 2; do
    p="//*[local-name()=\"g\"][@id=\"panel-$k\"]"
    ticks=$(texts out.svg "$p/*[@class=\"yticks\"]/*[local-name()=\"text\"]" | tr '\n' ' ')
    echo "panel $k: ticks $ticks; clipped series: $(xp out.svg "count($p/*[@class=\"series\"][@clip-path])"); clip paths: $(xp out.svg "count($p/*[local-name()=\"clipPath\"])")"
done
echo "# without --fmax: the whole range of the values"
vtplot -c a_w1_imf1_freq_1_m hht.csv > all.svg; echo "exit $?"
echo "top tick: $(xp all.svg 'string((//*[@class="yticks"]/*[local-name()="text"])[last()])')"
