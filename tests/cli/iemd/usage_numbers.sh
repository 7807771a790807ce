#!/bin/sh
iemd -n x
echo "exit $?"
iemd -n -1
echo "exit $?"
iemd -n 1e3
echo "exit $?"
iemd -n 99999999999
echo "exit $?"
iemd --max-sifts 0
echo "exit $?"
iemd --max-sifts 1.5
echo "exit $?"
iemd --max-sifts ""
echo "exit $?"
