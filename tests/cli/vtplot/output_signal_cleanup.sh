#!/bin/sh
# SIGTERM while vtplot waits for input: the temporary -o file is removed
# and vtplot dies by the signal
mkfifo in.fifo
vtplot -o out.svg in.fifo &
pid=$!
exec 3> in.fifo
printf 'x_m,a_m_s2\n0,1\n' >&3
i=0
while [ $i -lt 200 ] && ! ls -A | grep -q '^\.out\.svg\.'; do sleep 0.1; i=$((i + 1)); done
ls -A | sed 's/^\.out\.svg\.[A-Za-z0-9]*$/.out.svg.XXXXXX/'
{ kill -TERM $pid; wait $pid; echo "exit $?"; } 2> /dev/null
exec 3>&-
ls -A
