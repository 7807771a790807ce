#!/bin/sh
# lint.sh groff|mandoc PAGE: fail on any diagnostic of the formatter.
#   groff -mdoc -Tutf8 -ww -z   (all warnings)
#   mandoc -Tlint -W warning    (warnings and errors; mandoc's STYLE notes
#                                such as "referenced manual not found" depend
#                                on the pages installed on the machine)
set -u
tool=$1 page=$2
case $tool in
groff) out=$(groff -mdoc -Tutf8 -ww -z "$page" 2>&1); rc=$? ;;
mandoc) out=$(mandoc -Tlint -W warning "$page" 2>&1); rc=$? ;;
*) echo "lint.sh: unknown tool $tool" >&2; exit 2 ;;
esac
if [ $rc -ne 0 ] || [ -n "$out" ]; then
    printf '%s\n' "$out"
    echo "FAIL $tool $page (exit $rc)"
    exit 1
fi
echo "ok $tool $(basename "$page")"
