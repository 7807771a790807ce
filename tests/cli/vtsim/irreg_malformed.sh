#!/bin/sh
for spec in 'harmonic:wavelength=x' 'harmonic:wavelength=10' 'harmonic:depth=0.005' \
    'harmonic:wavelength=0,depth=0.005' 'harmonic:wavelength=-10,depth=0.005' \
    'harmonic:wavelength=10,depth=0.005,depth=0.001' 'harmonic:wavelength=10,depth=0.005,at=3' \
    'harmonic:wavelength=10,depth=0.005,' 'harmonic:wavelength=10,,depth=0.005' \
    'harmonic:wavelength=10,depth' 'harmonic:wavelength=10,depth=5mm' \
    'harmonic:wavelength=10,depth=0.005,from=50,to=40' 'harmonic' 'harmonic:' \
    'sine:wavelength=10,depth=0.005' ':wavelength=10' 'cosine:wavelength=1,depth=0.001' \
    'cosine:wavelength=1,depth=0.001,at=3,phase=1' 'profile:'; do
    vtsim -i "$spec"
    echo "exit $?"
done 2>&1 | grep -v -e '^usage: ' -e "^Try 'vtsim --help'.$"
