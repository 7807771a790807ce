#!/bin/sh
vtplot --version
vtplot -V
