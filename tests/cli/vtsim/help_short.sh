#!/bin/sh
# -h prints the same as --help, and wins over everything after it
vtsim --help > long.txt
vtsim -h -s no_such_key=1 > short.txt
echo "exit $?"
cmp long.txt short.txt && echo same
