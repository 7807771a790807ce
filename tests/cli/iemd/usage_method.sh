#!/bin/sh
iemd -m foo
echo "exit $?"
iemd -m EMD
echo "exit $?"
iemd -m eemd-x
echo "exit $?"
# the ensemble options need an ensemble method
iemd -m emd --ensemble 10
echo "exit $?"
iemd --noise 0.1
echo "exit $?"
iemd --seed 3 -m iemd
echo "exit $?"
