#!/bin/sh
# the reader closes the pipe early: quiet, and a success
vtsim | head -n 2 > two.csv
echo "pipeline exit $?"
wc -l < two.csv
# the same with SIGPIPE ignored: vtsim sees EPIPE and exits 0 by itself
(trap "" PIPE; { vtsim; echo "vtsim exit $?" > status; } | head -n 2 > /dev/null)
cat status
(trap "" PIPE; { vtsim --list-params; echo "list exit $?" > status; } | head -n 1 > /dev/null)
cat status
