#!/bin/sh
# every parameter with unit, default and range; derived values of the seed
vtsim --list-params > params.txt
echo "exit $?"
grep -E '^  car_mass_kg +Mc +kg +52000 +52000 +\(0, 1e\+07\] +car body mass$' params.txt
grep -E '^  sleeper_mass_kg +Ms +kg +170 +170 +\(0, 10000\] ' params.txt > /dev/null && echo "sleeper_mass_kg listed"
grep -E '^  rail_model +- +enum +element +element +\[0, 1\] \(element\|modal\) ' params.txt > /dev/null && echo "rail_model listed"
grep -E '^\[(vehicle|contact|track|ballast|discretisation|run|derived)\]' params.txt
grep -E '^  (G|P0|delta0|kH|p0|s0) +=' params.txt
n=$(grep -c -E '^  [a-z][A-Za-z0-9_]* +[A-Za-z_-]+ +[^ =]+ ' params.txt)
echo "parameter lines: $n"
# -s and -p count before and after --list-params
printf 'car_mass_kg = 40000\n' > light.params
vtsim -s Mc=40000 --list-params | grep -E '^  P0 +='
vtsim --list-params -p light.params | grep -E '^  (car_mass_kg|P0 +=)'
vtsim --list-params -s rail_model=modal | grep -E '^  (rail_model|L  =|modes =)'
