#!/bin/sh
printf 'x_m,a_m_s2\n' > in.csv
iemd in.csv
