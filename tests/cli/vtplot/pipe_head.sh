#!/bin/sh
# the reader closes the pipe early: quiet, and a success
vtplot "$DATA/signals/axlebox_x_m.csv" | head -n 1
(trap "" PIPE; { vtplot "$DATA/signals/axlebox_x_m.csv"; echo "vtplot exit $?" > status; } | head -c 10 > /dev/null)
cat status
