#!/bin/sh
# column names and titles come from user data: escaped, still well-formed
. "$CASE_DIR/xml.inc"
need_xmllint
printf 'x_m,a<b>&_m,"q""uote'"'"'_m"\n0,1,2\n1,2,3\n' > in.csv
vtplot --title "<&\"'>" -c 2,3 in.csv > out.svg; echo "exit $?"
xmllint --noout out.svg && echo well-formed
texts out.svg '//*[@class="legend"]/*[local-name()="text"]'
xp out.svg 'string(//*[@class="title"])'
xp out.svg 'string(/*/*[local-name()="title"])'
grep -c 'a&lt;b&gt;&amp;' out.svg
echo "# bytes that are not UTF-8 and control characters are replaced"
printf 'x_m,bad\377\001_m\n0,1\n1,2\n' > bad.csv
vtplot bad.csv > bad.svg; echo "exit $?"
xmllint --noout bad.svg && echo well-formed
