#!/bin/sh
# extract.sh KIND PAGE OUT: write the literal block of PAGE between the
# lines '.\" mantest: KIND begin' and '.\" mantest: KIND end' to OUT, with
# the roff escapes \e, \& and \- undone.  Fails when there is no such block.
set -u
kind=$1 page=$2 out=$3
awk -v b=".\\\\\" mantest: $kind begin" -v e=".\\\\\" mantest: $kind end" '
    $0 == b { on = 1; found = 1; next }
    $0 == e { on = 0; next }
    on && /^\.(Bd|Ed)( |$)/ { next }
    on { print }
    END { exit found ? 0 : 1 }' "$page" |
    sed -e 's/\\e/\\/g' -e 's/\\&//g' -e 's/\\-/-/g' > "$out.tmp" &&
    [ -s "$out.tmp" ] && mv "$out.tmp" "$out" || {
    echo "extract.sh: no '$kind' example in $page" >&2; rm -f "$out.tmp"; exit 1; }
