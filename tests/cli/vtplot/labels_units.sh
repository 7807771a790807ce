#!/bin/sh
# axis labels carry the units of the column names (vtc-csv(5))
. "$CASE_DIR/xml.inc"
need_xmllint
printf 'x_m,a_w1_m_s2,f_1_m,F_wr1_N,M_N_m,v_m_s,w_rad_s,ratio_1,n_Hz,t_s,V_km_h,plain\n' > in.csv
printf '0,1,2,3,4,5,6,7,8,9,10,11\n1,2,3,4,5,6,7,8,9,10,11,12\n' >> in.csv
vtplot in.csv > out.svg; echo "exit $?"
xmllint --noout out.svg && echo well-formed
texts out.svg '//*[@class="ylabel"]'
texts out.svg '//*[@class="xlabel"]'
vtplot -x t_s -c 2 in.csv > t.svg; echo "exit $?"
texts t.svg '//*[@class="xlabel"]'
