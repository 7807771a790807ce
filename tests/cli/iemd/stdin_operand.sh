#!/bin/sh
iemd "$DATA/signals/axlebox_x_m.csv" > file.csv
iemd < "$DATA/signals/axlebox_x_m.csv" > stdin.csv
iemd - < "$DATA/signals/axlebox_x_m.csv" > dash.csv
cat "$DATA/signals/axlebox_x_m.csv" | iemd > pipe.csv
cmp file.csv stdin.csv && cmp file.csv dash.csv && cmp file.csv pipe.csv && echo same
# options may follow the operand
iemd "$DATA/signals/axlebox_x_m.csv" -n 1 | head -n 1
