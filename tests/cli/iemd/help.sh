#!/bin/sh
iemd --help
