#!/bin/sh
# Checks on share/emd/emd_cdef.h, the FFI form of emd.h (docs/conventions.md §3, §12):
#   check_cdef.sh CDEF clean              no '#' line, no __attribute__, no
#                                         GNU keyword (__extension__, __asm__ ...)
#   check_cdef.sh CDEF compiles CC        valid C99 after <stddef.h>, <stdint.h>
#   check_cdef.sh CDEF exports MAP [EXCLUDE_ERE]
#                                         the functions it declares are exactly
#                                         the globals of the version script
set -eu
cdef=$1 mode=$2
[ -s "$cdef" ] || { echo "FAIL: $cdef missing or empty"; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

case $mode in
clean)
    status=0
    if grep -n '^[[:space:]]*#' "$cdef" > "$tmp/bad"; then
        echo "FAIL: preprocessor lines left in $cdef:"; sed 's/^/    /' "$tmp/bad"; status=1
    fi
    if grep -nE '__attribute__|__extension__|__asm__|__declspec|__inline|__restrict' "$cdef" > "$tmp/bad"; then
        echo "FAIL: compiler extensions in $cdef:"; sed 's/^/    /' "$tmp/bad"; status=1
    fi
    [ $status -eq 0 ] && echo "OK: $cdef is cdef-clean ($(grep -c . "$cdef") lines)"
    exit $status
    ;;
compiles)
    cc=$3
    abs=$(cd "$(dirname "$cdef")" && pwd)/$(basename "$cdef")
    printf '#include <stddef.h>\n#include <stdint.h>\n#include "%s"\n' "$abs" > "$tmp/tu.c"
    "$cc" -std=c99 -pedantic-errors -Wall -Wextra -Werror -fsyntax-only "$tmp/tu.c"
    echo "OK: $cdef compiles as C99 with only <stddef.h> and <stdint.h>"
    ;;
exports)
    map=$3 exclude=${4:-}
    here=$(dirname "$0")
    awk -f "$here/mapsyms.awk" "$map" | awk '{print $2}' | sort -u > "$tmp/map"
    # identifiers directly followed by '(' at file level: function declarations
    tr '\n' ' ' < "$cdef" | grep -oE '[A-Za-z_][A-Za-z0-9_]*[[:space:]]*\(' |
        sed 's/[[:space:]]*($//' | grep -E '^emd_' | sort -u > "$tmp/decl"
    if [ -n "$exclude" ]; then
        grep -Ev "$exclude" "$tmp/map" > "$tmp/m2" || true; mv "$tmp/m2" "$tmp/map"
        grep -Ev "$exclude" "$tmp/decl" > "$tmp/d2" || true; mv "$tmp/d2" "$tmp/decl"
    fi
    if ! cmp -s "$tmp/map" "$tmp/decl"; then
        echo "FAIL: functions declared in emd.h differ from the version script"
        echo "  in the map only:"; comm -23 "$tmp/map" "$tmp/decl" | sed 's/^/    /'
        echo "  in the header only:"; comm -13 "$tmp/map" "$tmp/decl" | sed 's/^/    /'
        exit 1
    fi
    echo "OK: the $(wc -l < "$tmp/decl") functions of emd.h are the globals of $(basename "$map")"
    ;;
*)
    echo "usage: $0 CDEF clean|compiles CC|exports MAP [EXCLUDE_ERE]" >&2
    exit 2
    ;;
esac
