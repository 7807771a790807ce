#!/bin/sh
iemd -x
echo "exit $?"
iemd --axis
echo "exit $?"
iemd -c
echo "exit $?"
iemd -o
echo "exit $?"
iemd --stop
echo "exit $?"
iemd -m
echo "exit $?"
