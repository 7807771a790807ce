#!/bin/sh
# SIGTERM while iemd waits for input: the temporary -o file is removed and
# iemd dies by the signal
mkfifo in.fifo
iemd -o out.csv in.fifo &
pid=$!
exec 3> in.fifo
printf 'x_m,a_m_s2\n0,1\n' >&3
i=0
while [ $i -lt 200 ] && ! ls -A | grep -q '^\.out\.csv\.'; do sleep 0.1; i=$((i + 1)); done
ls -A | sed 's/^\.out\.csv\.[A-Za-z0-9]*$/.out.csv.XXXXXX/'
# (the shell's own "Terminated" job report is not iemd's: keep it out)
{ kill -TERM $pid; wait $pid; echo "exit $?"; } 2> /dev/null
exec 3>&-
ls -A
