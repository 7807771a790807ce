#!/bin/sh
iemd -- -no-such-file.csv
