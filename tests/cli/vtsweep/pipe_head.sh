#!/bin/sh
# the reader closes the pipe early: quiet, and a success
vtsweep --speeds 150:350:10 | head -n 2 > two.csv
echo "pipeline exit $?"
cut -d, -f1 two.csv
# the same with SIGPIPE ignored: vtsweep sees EPIPE and exits 0 by itself
(trap "" PIPE; { vtsweep --speeds 150:350:10 --jobs 2; echo "vtsweep exit $?" > status; } | head -n 1 > /dev/null)
cat status
