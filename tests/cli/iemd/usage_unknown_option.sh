#!/bin/sh
iemd --bogus
echo "exit $?"
iemd -q
echo "exit $?"
iemd --float=1
echo "exit $?"
iemd --s
echo "exit $?"
