#!/bin/sh
# an error on line 3 of a parameter file: exit 65, file:3
printf '# test\ncar_mass_kg = 50000\nno_such_key = 1\n' > unknown.params
vtsim -p unknown.params
echo "exit $?"
printf 'car_mass_kg = 50000\n\nsleeper_mass_kg = -3\n' > range.params
vtsim -p range.params
echo "exit $?"
printf 'car_mass_kg = 50000\n# x\nsleeper_mass_kg 170\n' > syntax.params
vtsim -p syntax.params
echo "exit $?"
printf 'car_mass_kg = 50000\n\nMs = 1.7e2kg\n' > number.params
vtsim -p number.params
echo "exit $?"
printf 'car_mass_kg = 50000\n\nrail_modes = 2.5\n' > integer.params
vtsim -p integer.params
echo "exit $?"
printf 'a = 1\nb\n= 3\n' > key.params
vtsim -p key.params
echo "exit $?"
printf 'Mc = 1\n\nMs =\n' > value.params
vtsim -p value.params
echo "exit $?"
