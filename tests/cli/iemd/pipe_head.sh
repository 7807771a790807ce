#!/bin/sh
# the reader closes the pipe early: quiet, and a success
iemd "$DATA/signals/axlebox_x_m.csv" | head -n 3 > three.csv
echo "pipeline exit $?"
wc -l < three.csv
# the same with SIGPIPE ignored: iemd sees EPIPE and exits 0 by itself
(trap "" PIPE; { iemd "$DATA/signals/axlebox_x_m.csv"; echo "iemd exit $?" > status; } | head -n 3 > /dev/null)
cat status
(trap "" PIPE; { iemd --help; echo "help exit $?" > status; } | head -n 1 > /dev/null)
cat status
