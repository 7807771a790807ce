#!/bin/sh
# --columns 2: the first half of the slots (rounded up) on the left, the
# rest on the right, top to bottom; --gap takes a slot and draws nothing.
# The seed's layout: IMFs 1..3 on the left, their frequencies on the right.
. "$CASE_DIR/xml.inc"
need_xmllint
iemd -m iemd-efm -n 3 --hilbert "$DATA/signals/axlebox_x_m.csv" > hht.csv; echo "iemd exit $?"
vtplot --columns 2 --each 'a_w1_imf?_m_s2' --each 'a_w1_imf?_freq_1_m' hht.csv > out.svg
echo "exit $?"
xmllint --noout out.svg && echo "well-formed, $(panels out.svg) panels"
i=1
while [ $i -le 6 ]; do
    p="//*[local-name()=\"g\"][@id=\"panel-$i\"]"
    echo "panel $i: x=$(xp out.svg "string($p/*[@class=\"frame\"]/@x)") y=$(xp out.svg "string($p/*[@class=\"frame\"]/@y)") $(xp out.svg "string($p/*[@class=\"ylabel\"])")"
    i=$((i + 1))
done
echo "# with the residue first on the left, a gap first on the right"
vtplot --columns 2 -c a_w1_res_m_s2 --each 'a_w1_imf?_m_s2' --gap --each 'a_w1_imf?_freq_1_m' hht.csv > gap.svg
echo "exit $?"
echo "$(panels gap.svg) panels"
p='//*[local-name()="g"][@id="panel-5"]'
echo "panel 5: x=$(xp gap.svg "string($p/*[@class=\"frame\"]/@x)") y=$(xp gap.svg "string($p/*[@class=\"frame\"]/@y)") $(xp gap.svg "string($p/*[@class=\"ylabel\"])")"
p='//*[local-name()="g"][@id="panel-2"]'
echo "panel 2: x=$(xp gap.svg "string($p/*[@class=\"frame\"]/@x)") y=$(xp gap.svg "string($p/*[@class=\"frame\"]/@y)") $(xp gap.svg "string($p/*[@class=\"ylabel\"])")"
