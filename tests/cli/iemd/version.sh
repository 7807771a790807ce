#!/bin/sh
iemd --version
iemd -V
