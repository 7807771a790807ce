#!/bin/sh
vtsweep --version
vtsweep -V
