#!/bin/sh
vtsim --list-channels
