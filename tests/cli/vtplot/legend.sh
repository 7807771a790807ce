#!/bin/sh
# a panel of several series has a legend with their names; one series: none
. "$CASE_DIR/xml.inc"
need_xmllint
printf 'x_m,a_w1_m_s2,a_w2_m_s2,a_w3_m_s2\n0,1,2,3\n1,2,3,1\n2,0,1,2\n' > in.csv
vtplot -c a_w1_m_s2,a_w2_m_s2,4 -c a_w1_m_s2 in.csv > out.svg; echo "exit $?"
xmllint --noout out.svg && echo well-formed
texts out.svg '//*[@id="panel-1"]/*[@class="legend"]/*[local-name()="text"]'
echo "series in panel 1: $(xp out.svg 'count(//*[@id="panel-1"]/*[@class="series"])')"
echo "legends in panel 2: $(xp out.svg 'count(//*[@id="panel-2"]/*[@class="legend"])')"
echo "panel 1 y label: $(xp out.svg 'string(//*[@id="panel-1"]/*[@class="ylabel"])')"
