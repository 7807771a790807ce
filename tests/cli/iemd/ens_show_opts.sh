#!/bin/sh
echo "# -m eemd: the EEMD preset and the ensemble defaults"
iemd -m eemd --show-opts
echo "# -m ceemdan with every ensemble option"
iemd -m ceemdan --ensemble 7 --noise 0.05 --seed 18446744073709551615 --threads 3 -n 4 --show-opts | tail -n 5
echo "# the conventions still apply on top of the preset"
iemd -m eemd --stop sd:0.3 --ends wu-huang --show-opts | grep -E "^(stop|sd_tol|ends) "
