#!/bin/sh
# -o through symbolic links replaces the file they name, not the links
mkdir sub
echo old > sub/real.csv
ln -s sub/real.csv link.csv
ln -s link.csv link2.csv
iemd "$DATA/signals/axlebox_x_m.csv" > want.csv
iemd -o link2.csv "$DATA/signals/axlebox_x_m.csv"
echo "exit $?"
cmp want.csv sub/real.csv && echo "target replaced"
[ -L link.csv ] && [ -L link2.csv ] && echo "links kept"
ls -A sub
