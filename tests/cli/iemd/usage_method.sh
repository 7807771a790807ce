#!/bin/sh
iemd -m foo
echo "exit $?"
iemd -m eemd
echo "exit $?"
iemd -m ceemdan
echo "exit $?"
iemd -m EMD
echo "exit $?"
