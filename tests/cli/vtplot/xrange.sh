#!/bin/sh
# --xmin/--xmax: the axis spans exactly that range; rows outside are left out
. "$CASE_DIR/xml.inc"
need_xmllint
cp "$DATA/signals/axlebox_x_m.csv" in.csv
vtplot --xmin 20 --xmax 40 in.csv > out.svg; echo "exit $?"
xmllint --noout out.svg && echo well-formed
texts out.svg '//*[@class="xticks"]/*[local-name()="text"]' | tr '\n' ' '; echo
xp out.svg 'string(//*[@class="series"]/@points)' | tr ' ' '\n' | wc -l
vtplot --xmin 500 in.csv; echo "exit $?"
vtplot --xmin 10.01 --xmax 10.02 in.csv; echo "exit $?"
