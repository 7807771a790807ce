#!/bin/sh
: > in.csv
iemd in.csv
