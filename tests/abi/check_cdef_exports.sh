#!/bin/sh
# The functions that an FFI header declares are exactly the globals of the
# library's version script (docs/conventions.md §3, §9, §12); check_cdef.sh's "exports"
# mode for any prefix (used for libvtc: share/vtc/vtc_cdef.h, libvtc.map).
#   check_cdef_exports.sh PREFIX CDEF MAP
set -eu
prefix=$1 cdef=$2 map=$3
[ -s "$cdef" ] || { echo "FAIL: $cdef missing or empty"; exit 1; }
here=$(dirname "$0")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

awk -f "$here/mapsyms.awk" "$map" | awk '{print $2}' | sort -u > "$tmp/map"
[ -s "$tmp/map" ] || { echo "FAIL: no global symbols parsed from $map"; exit 1; }
# identifiers directly followed by '(' at file level: function declarations
# (a function-pointer typedef "(*name)(" does not match)
tr '\n' ' ' < "$cdef" | grep -oE '[A-Za-z_][A-Za-z0-9_]*[[:space:]]*\(' |
    sed 's/[[:space:]]*($//' | grep -E "^${prefix}" | sort -u > "$tmp/decl" || true
if ! cmp -s "$tmp/map" "$tmp/decl"; then
    echo "FAIL: functions declared in $(basename "$cdef") differ from $(basename "$map")"
    echo "  in the map only:"; comm -23 "$tmp/map" "$tmp/decl" | sed 's/^/    /'
    echo "  in the header only:"; comm -13 "$tmp/map" "$tmp/decl" | sed 's/^/    /'
    exit 1
fi
echo "OK: the $(wc -l < "$tmp/decl") ${prefix}* functions of $(basename "$cdef") are the globals of $(basename "$map")"
