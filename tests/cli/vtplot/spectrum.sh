#!/bin/sh
# a Hilbert spectrum of iemd --hilbert output, with its colour bar
. "$CASE_DIR/xml.inc"
need_xmllint
iemd --hilbert "$DATA/signals/axlebox_x_m.csv" > hht.csv; echo "iemd exit $?"
vtplot --spectrum a_w1 -c a_w1_imf1_m_s2 hht.csv > out.svg; echo "exit $?"
xmllint --noout out.svg && echo well-formed
echo "panels: $(panels out.svg)"
p='//*[local-name()="g"][@id="panel-1"]'
echo "colour bars: $(xp out.svg "count($p/*[@class=\"colorbar\"])")"
echo "colour bar steps: $(xp out.svg "count($p/*[@class=\"colorbar\"]/*[local-name()=\"rect\"][@fill!=\"none\"])")"
n=$(xp out.svg "count($p/*[@class=\"spectrum\"]/*[local-name()=\"path\"])")
[ "$n" -gt 10 ] && echo "spectrum: more than 10 colour levels used"
xp out.svg "string($p/*[@class=\"ylabel\"])"
xp out.svg "string($p/*[@class=\"colorbar\"]/*[@class=\"cbarlabel\"])"
echo "# a time axis: frequencies in Hz; --fmax and --bins"
iemd -n 3 --hilbert "$DATA/signals/wheelset_t_s.csv" > t.csv; echo "iemd exit $?"
vtplot --spectrum a_w1 --fmax 200 --bins 20 t.csv > t.svg; echo "exit $?"
xmllint --noout t.svg && echo well-formed
xp t.svg 'string(//*[@class="ylabel"])'
echo "top frequency tick: $(xp t.svg 'string((//*[@class="yticks"]/*[local-name()="text"])[last()])')"
echo "# no amplitude/frequency pairs with that prefix"
vtplot --spectrum F_wr1 t.csv; echo "exit $?"
