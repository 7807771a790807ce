#!/bin/sh
printf '# made by hand\n#\nx_m,a_m_s2\n' > in.csv
iemd in.csv
