#!/bin/sh
# well-formed SVG 1.1 with one <g class="panel"> per requested panel
. "$CASE_DIR/xml.inc"
need_xmllint
in=$DATA/signals/wheelset_t_s.csv
vtplot "$in" > default.svg; echo "exit $?"
xmllint --noout default.svg && echo "default: well-formed"
echo "default (one per column but the axis): $(panels default.svg)"
xp default.svg 'concat(name(/*), " ", namespace-uri(/*), " ", /*/@version, " ", /*/@viewBox)'
head -n 1 default.svg
vtplot -c a_w1_m_s2 -c F_wr1_N -c 2 "$in" > three.svg; echo "exit $?"
xmllint --noout three.svg && echo "three: well-formed, $(panels three.svg) panels"
xp three.svg 'string(//*[local-name()="g"][@class="panel"][3]/@id)'
vtplot --each '*_N' --gap --each 'a_*' "$in" > each.svg; echo "exit $?"
xmllint --noout each.svg && echo "each + gap: $(panels each.svg) panels"
echo "# deterministic bytes"
vtplot -c a_w1_m_s2 -c F_wr1_N -c 2 "$in" | cmp - three.svg && echo same
