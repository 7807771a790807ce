#!/bin/sh
# key = value lines, '#' comments, blank lines, aliases and enum names;
# files in order, then -s, then --speed
cat > a.params <<'P'
# a lighter car on the modal rail
car_mass_kg = 40000
Mt=3000   # alias, no blanks

rail_model = modal
	tread =	conical
speed_m_s = 50
P
printf 'Mt = 2800\r\nrail_modes = 90\r\n' > b.params
vtsim -p a.params -p b.params --list-params > p.txt
echo "exit $?"
grep -E '^  (car_mass_kg|bogie_mass_kg|rail_model|tread|rail_modes|speed_m_s) ' p.txt | awk '{ print $1, $4 }'
vtsim -s Mt=2600 -p a.params --speed 36 --params b.params --list-params | grep -E '^  (bogie_mass_kg|speed_m_s) ' | awk '{ print $1, $4 }'
