#!/bin/sh
vtplot --help
