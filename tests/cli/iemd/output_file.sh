#!/bin/sh
umask 022
iemd "$DATA/signals/axlebox_x_m.csv" > stdout.csv
iemd -o out.csv "$DATA/signals/axlebox_x_m.csv"
echo "exit $?"
cmp stdout.csv out.csv && echo "-o = stdout"
ls -A
ls -l out.csv | cut -c1-10
echo "# replaces an existing file"
echo old > out.csv
iemd --output out.csv "$DATA/signals/axlebox_x_m.csv"
cmp stdout.csv out.csv && echo replaced
echo "# the output may be the input"
cp "$DATA/signals/axlebox_x_m.csv" self.csv
iemd -o self.csv self.csv
cmp stdout.csv self.csv && echo "in place"
echo "# devices are written directly"
iemd -o /dev/null "$DATA/signals/axlebox_x_m.csv"
echo "exit $?"
ls -A
