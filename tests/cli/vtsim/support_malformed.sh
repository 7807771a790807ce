#!/bin/sh
# every error path of -i void and -i fastener: the parser's and libvtc's
for spec in 'void:' 'void:sleepers=2' 'void:at=x' 'void:at=30,sleepers=0' \
    'void:at=30,sleepers=2.5' 'void:at=30,sleepers=100001' 'void:at=30,gap=-1' \
    'void:at=30,scale=1' 'void:at=30,at=31' 'void:at=30,gap' 'void:at=1e300' \
    'fastener:at=30' 'fastener:scale=0.5' 'fastener:at=30,scale=-1' \
    'fastener:at=30,scale=1.5' 'fastener:at=30,gap=1' 'fastener:at=30,,scale=1' \
    'fastener:'; do
    vtsim -i "$spec" --length 1
    echo "exit $?"
done 2>&1 | grep -v -e '^usage: ' -e "^Try 'vtsim --help'.$"
