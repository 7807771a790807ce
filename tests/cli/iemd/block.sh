#!/bin/sh
# --block N --overlap M (libemd emd_block_*): a record of at most one block
# is the whole decomposition byte for byte, whatever the block's length;
# longer records: the stitched
# rows sum to the signal (double and --float); -n fixes the rows per block;
# --show-opts lists the block settings
x="$DATA/signals/axlebox_x_m.csv"
iemd -m emd -n 5 "$x" > whole.csv
iemd -m emd -n 5 --block 2000 --overlap 500 "$x" > one.csv
cmp whole.csv one.csv && echo "one block: identical"
# a block far longer than the record (4e9 samples): the buffers are the
# record's, the rows the same bytes
iemd -m emd -n 5 --block 4000000000 "$x" > huge.csv
cmp whole.csv huge.csv && echo "a block of 4e9 samples: identical"
iemd -m emd -n 4 --block 512 --overlap 128 "$x" > b.csv
echo "exit $?"
head -n 1 b.csv
awk -F, -v axis=x_m -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-12 -f "$CLI_BIN/recon.awk" "$x" b.csv
iemd --float --block 300 "$x" > f.csv
awk -F, -v axis=x_m -v col=a_w1_m_s2 -v base=a_w1 -v unit=m_s2 -v tol=1e-5 -f "$CLI_BIN/recon.awk" "$x" f.csv
iemd --block 1024 --show-opts | tail -n 3
iemd -n 3 --block 1024 --overlap 0 --show-opts | tail -n 3
