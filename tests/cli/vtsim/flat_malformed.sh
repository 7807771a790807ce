#!/bin/sh
# every error path of -i flat: the parser's (usage errors) and libvtc's
# range checks against the wheel radius (usage errors naming the bound)
for spec in 'flat:' 'flat:length=0.05' 'flat:wheelset=1' 'flat:wheelset=0,length=0.05' \
    'flat:wheelset=5,length=0.05' 'flat:wheelset=1.5,length=0.05' \
    'flat:wheelset=1,length=0' 'flat:wheelset=1,length=-0.05' 'flat:wheelset=1,length=1' \
    'flat:wheelset=1,length=0.05,depth=0' 'flat:wheelset=1,length=0.05,depth=-0.001' \
    'flat:wheelset=1,length=0.05,depth=0.5' 'flat:wheelset=1,length=0.05,shape=square' \
    'flat:wheelset=1,length=0.05,shape=' 'flat:wheelset=1,length=0.05,angle=x' \
    'flat:wheelset=1,length=0.05,width=3' 'flat:wheelset=1,wheelset=2,length=0.05' \
    'flat:wheelset=1,,length=0.05' 'flat:wheelset=1,length'; do
    vtsim -i "$spec" --length 1
    echo "exit $?"
done 2>&1 | grep -v -e '^usage: ' -e "^Try 'vtsim --help'.$"
# the bound follows the wheel radius of the parameters
vtsim -s wheel_radius_m=0.2 -i flat:wheelset=1,length=0.45 --length 1 2>&1 >/dev/null |
    grep -v -e '^usage: ' -e "^Try 'vtsim --help'.$"
vtsim -s wheel_radius_m=0.2 -i flat:wheelset=1,length=0.45 --length 1 >/dev/null 2>&1
echo "exit $?"
