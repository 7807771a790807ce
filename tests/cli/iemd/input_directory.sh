#!/bin/sh
mkdir d
iemd d
