#!/bin/sh
# CRLF, comments and a BOM before the header, a quoted header, other number forms,
# no final newline, an extra unused column with text in it
printf '\357\273\277# sample\r\n# x in metres\r\n"x_m","a_m_s2",note\r\n' > in.csv
awk -F, 'NR > 1 { printf "%s,%s,text %d\r\n", $1, $2, NR }' "$DATA/signals/axlebox_x_m.csv" >> in.csv
printf '100.00,+1.5e+00,last' >> in.csv
{ echo 'x_m,a_m_s2'; awk -F, 'NR > 1 { print $1 "," $2 }' "$DATA/signals/axlebox_x_m.csv"; echo '100.00,1.5'; } > plain.csv
iemd in.csv > a.csv
echo "exit $?"
iemd plain.csv > b.csv
cmp a.csv b.csv && echo same
head -n 1 a.csv | cut -d, -f1,2
printf 'x_m,a_m_s2\n0,.5\n1,5.\n2,-0.0\n3,1E2\n4,2e-400\n5,1\n' > forms.csv
iemd forms.csv > /dev/null
echo "forms exit $?"
