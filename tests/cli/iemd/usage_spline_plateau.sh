#!/bin/sh
iemd --spline cubic
echo "exit $?"
iemd --spline
echo "exit $?"
iemd --plateau middle
echo "exit $?"
iemd --plateau ""
echo "exit $?"
