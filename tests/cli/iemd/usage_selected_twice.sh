#!/bin/sh
iemd -c 2 -c a_w1_m_s2 "$DATA/signals/axlebox_x_m.csv"
