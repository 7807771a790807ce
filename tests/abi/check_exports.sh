#!/bin/sh
# abi/exports: the dynamic symbols libemd.so defines are exactly the globals of
# lib/emd/libemd.map, each bound to the version node it is listed in; the
# SONAME is libemd.so.MAJOR.  docs/conventions.md §9.
#   check_exports.sh NM READELF LIB MAP SONAME [EXCLUDE_ERE]
set -eu
nm=$1 readelf=$2 lib=$3 map=$4 soname=$5 exclude=${6:-}
here=$(dirname "$0")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

awk -f "$here/mapsyms.awk" "$map" | awk '{print $2 "@@" $1}' > "$tmp/all"
if [ -n "$exclude" ]; then
    grep -Ev "$exclude" "$tmp/all" > "$tmp/expected" || true
else
    cp "$tmp/all" "$tmp/expected"
fi
sort -u -o "$tmp/expected" "$tmp/expected"
[ -s "$tmp/expected" ] || { echo "FAIL: no global symbols parsed from $map"; exit 1; }

# "A" entries are the version nodes themselves (e.g. LIBEMD_0.1).
"$nm" -D --defined-only "$lib" | awk '$2 != "A" {print $3}' | sort -u > "$tmp/actual"

status=0
if ! cmp -s "$tmp/expected" "$tmp/actual"; then
    echo "FAIL: exported symbols differ from $map"
    echo "  only in the map (missing or wrong node):"
    comm -23 "$tmp/expected" "$tmp/actual" | sed 's/^/    /'
    echo "  only in the library (not in the map, or wrong node):"
    comm -13 "$tmp/expected" "$tmp/actual" | sed 's/^/    /'
    status=1
fi

got=$("$readelf" -d "$lib" | sed -n 's/.*(SONAME).*\[\(.*\)\].*/\1/p')
if [ "$got" != "$soname" ]; then
    echo "FAIL: SONAME is '$got', expected '$soname'"
    status=1
fi

if [ $status -eq 0 ]; then
    echo "OK: $(wc -l < "$tmp/actual") symbols match $map; SONAME $soname"
fi
exit $status
