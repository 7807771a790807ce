#!/bin/sh
vtsweep --help
