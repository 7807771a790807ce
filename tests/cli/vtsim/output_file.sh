#!/bin/sh
vtsim --length 3 --dx 0.5 -o out.csv
echo "exit $?"
vtsim --length 3 --dx 0.5 > stdout.csv
cmp out.csv stdout.csv && echo same
# an existing file is replaced
echo old > out.csv
vtsim --length 3 --dx 0.5 --output out.csv && cmp out.csv stdout.csv && echo replaced
# a usage error leaves the file alone
echo old > kept.csv
vtsim -o kept.csv -s no_such_key=1 2> /dev/null
echo "exit $?"
cat kept.csv
