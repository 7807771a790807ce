#!/bin/sh
vtsim --help
