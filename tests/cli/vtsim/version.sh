#!/bin/sh
vtsim --version
vtsim -V
