#!/bin/sh
mkdir d
vtplot d
