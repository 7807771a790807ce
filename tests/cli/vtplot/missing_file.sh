#!/bin/sh
vtplot no-such-file.csv
