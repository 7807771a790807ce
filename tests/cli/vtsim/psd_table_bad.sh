#!/bin/sh
# bad PSD tables: file:line and exit 65 (66 when missing); a band outside the
# table is a usage error (64)
t() { printf '%b' "$2" > "$1"; vtsim -i "psd:spectrum=table:$1$3" --length 1; echo "exit $?"; }
t cols.csv 'f,S\n0.1,1e-6\n1,1e-8\n'
t nos.csv 'f_1_m,S_m2_rad_m\n0.1,1e-6\n1,1e-8\n'
t order.csv 'f_1_m,S_m2_1_m\n0.1,1e-6\n0.05,1e-8\n'
t zero.csv 'f_1_m,S_m2_1_m\n0.1,1e-6\n1,0\n'
t neg.csv 'omega_rad_m,S_m2_rad_m\n-0.1,1e-6\n1,1e-8\n'
t one.csv 'f_1_m,S_m2_1_m\n0.1,1e-6\n'
t nan.csv 'f_1_m,S_m2_1_m\n0.1,1e-6\n1,x\n'
t ok.csv 'f_1_m,S_m2_1_m\n0.01,1e-6\n1,1e-10\n' ',band=0.5:50'
vtsim -i psd:spectrum=table:missing.csv --length 1
echo "exit $?"
