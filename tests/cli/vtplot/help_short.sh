#!/bin/sh
# -h prints the same as --help
vtplot -h > short.txt
vtplot --help > long.txt
cmp short.txt long.txt && echo same
