#!/bin/sh
echo "# -m pyemd, every convention overridden"
iemd -m pyemd --stop rilling:0.1,0.6,0.1 --ends wu-huang --spline natural --plateau drop \
    --no-refine --max-sifts 50 -n 3 --strict --classic --show-opts
echo "# --stop sd:0.3 --ends mirror:3"
iemd --stop sd:0.3 --ends mirror:3 --show-opts | grep -E "^(stop|sd_tol|ends|mirror_n) "
echo "# --stop snumber:5 --ends endpoints"
iemd --stop snumber:5 --ends endpoints --show-opts | grep -E "^(stop|s_number|ends) "
echo "# --stop fixed:7 --ends none --plateau round"
iemd --stop fixed:7 --ends none --plateau round --show-opts | grep -E "^(stop|fixed_sifts|ends|plateau) "
echo "# rule names without parameters keep the preset values"
iemd -m pyemd --stop rilling --show-opts | grep -E "^(stop|rilling_t1|rilling_t2|rilling_alpha) "
echo "# the last --stop wins"
iemd --stop sd:0.3 --stop fixed:5 --show-opts | grep -E "^(stop|fixed_sifts) "
echo "# -m after the conventions still applies them on top of the preset"
iemd --no-refine -m emd --show-opts | grep -E "^(method|mean|refine) "
