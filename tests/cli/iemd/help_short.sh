#!/bin/sh
iemd -h > short.txt
iemd --help > long.txt
cmp short.txt long.txt && echo "-h = --help"
# the help goes to stdout and ends the program before any input is read
iemd --help -c nosuch /nonexistent.csv > /dev/null && echo "exit 0"
