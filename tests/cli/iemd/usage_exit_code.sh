#!/bin/sh
iemd --nonsense
