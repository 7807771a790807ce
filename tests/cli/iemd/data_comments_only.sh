#!/bin/sh
printf '# only\n# comments\n' > in.csv
iemd in.csv
