#!/bin/sh
# options_sync.sh PROGRAM PAGE: the long options of PROGRAM --help and of
# its manual page are the same set (docs/conventions.md §13: keep them in step).
set -u
prog=$1 page=$2
help=$("$prog" --help | grep -o -- '--[a-z][a-z-]*' | sort -u) || exit 1
man=$(grep -o 'Fl \\-[a-z][a-z\\-]*' "$page" | sed -e 's/^Fl //' -e 's/\\-/-/g' -e 's/^-/--/' | sort -u)
if [ "$help" != "$man" ]; then
    echo "long options differ between --help (<) and $(basename "$page") (>):"
    printf '%s\n' "$help" > "${TMPDIR:-/tmp}/opts.help.$$"
    printf '%s\n' "$man" | diff "${TMPDIR:-/tmp}/opts.help.$$" - ; rm -f "${TMPDIR:-/tmp}/opts.help.$$"
    exit 1
fi
echo "ok: $(printf '%s\n' "$help" | wc -l) long options in both"
