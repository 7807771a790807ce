#!/bin/sh
for m in iemd iemd-env emd pyemd; do
    echo "# -m $m"
    iemd -m $m --show-opts
done
echo "# no -m"
iemd --show-opts
