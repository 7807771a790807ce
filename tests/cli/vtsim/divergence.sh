#!/bin/sh
# runaway_m below the static car body position (0.113 m down): the run
# stops at the first check with exit 1; the rows written are complete
vtsim -s runaway_m=0.05 > out.csv
echo "exit $?"
head -n 1 out.csv | cut -d, -f1-3
awk -F, -f "$CASE_DIR/rows.awk" out.csv
tail -c 1 out.csv | od -An -c | tr -d ' '
