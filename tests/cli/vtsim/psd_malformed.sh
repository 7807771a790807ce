#!/bin/sh
# every error path of -i psd: one line naming the key, exit 64
for spec in 'psd:' 'psd:band=1:80' 'psd:spectrum=german' 'psd:spectrum=fra:7' \
    'psd:spectrum=fra:' 'psd:spectrum=table:' 'psd:spectrum=german-low,band=80' \
    'psd:spectrum=german-low,band=80:1' 'psd:spectrum=german-low,band=x:80' \
    'psd:spectrum=german-low,seed=-1' 'psd:spectrum=german-low,seed=1,seed=2' \
    'psd:spectrum=german-low,rms=0' 'psd:spectrum=german-low,taper=-1' \
    'psd:spectrum=german-low,waves=8' 'psd:spectrum=german-low,from=50,to=40' \
    'psd:spectrum=german-low,depth=1' 'psd:spectrum=german-low,' \
    'psd:spectrum=german-low,from=0,to=100,taper=60' \
    'psd:spectrum=german-low,band=0.001:80' 'psd:spectrum' 'psd:spectrum=german-low,to=1mm'; do
    vtsim -i "$spec"
    echo "exit $?"
done 2>&1 | grep -v -e '^usage: ' -e "^Try 'vtsim --help'.$"
