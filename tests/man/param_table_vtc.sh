#!/bin/sh
# param_table_vtc.sh [--update] GENERATOR PAGE: the parameter table of
# libvtc(3) -- the lines of PAGE between '.\" vtc_param_table begin' and
# '.\" vtc_param_table end' -- is the output of GENERATOR
# (man/gen/vtc_param_table.c, which prints it from vtc_param_describe(), that
# is from lib/vtc/params.def).  Fails, showing the difference, when it is
# not; with --update, rewrites the block of PAGE instead.
#
#   cmake --build build --target vtc_param_table
#   sh tests/man/param_table_vtc.sh --update build/tests/man/vtc_param_table man/man3/libvtc.3
set -u
update=0
[ "${1:-}" = --update ] && { update=1; shift; }
[ $# -eq 2 ] || { echo "usage: param_table_vtc.sh [--update] GENERATOR PAGE" >&2; exit 2; }
gen=$1 page=$2
begin='.\" vtc_param_table begin'
end='.\" vtc_param_table end'
tmp=$(mktemp -d "${TMPDIR:-/tmp}/vtc-param-table.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT

"$gen" > "$tmp/want" || { echo "FAIL: $gen failed"; exit 1; }
[ -s "$tmp/want" ] || { echo "FAIL: $gen printed nothing"; exit 1; }
[ "$(grep -cxF "$begin" "$page")" = 1 ] && [ "$(grep -cxF "$end" "$page")" = 1 ] || {
    echo "FAIL: $page needs exactly one '$begin' and one '$end' line"; exit 1; }
# (the markers go through the environment: awk -v would eat their backslash)
export begin end
awk '$0 == ENVIRON["end"] { on = 0 } on { print } $0 == ENVIRON["begin"] { on = 1 }' \
    "$page" > "$tmp/have"

if [ $update -eq 1 ]; then
    want=$tmp/want; export want
    awk '
        $0 == ENVIRON["begin"] { print; while ((getline l < ENVIRON["want"]) > 0) print l
                                 skip = 1; next }
        $0 == ENVIRON["end"] { skip = 0 }
        !skip { print }' "$page" > "$tmp/page" && cat "$tmp/page" > "$page" || exit 1
    echo "updated the parameter table of $page ($(grep -c '^\.It Va' "$tmp/want") parameters)"
    exit 0
fi
if ! cmp -s "$tmp/want" "$tmp/have"; then
    echo "FAIL: the parameter table of $(basename "$page") is not what $(basename "$gen") prints"
    diff -u "$tmp/have" "$tmp/want" | sed 's/^/    /'
    echo "regenerate it: sh $0 --update $gen $page"
    exit 1
fi
echo "ok: the parameter table of $(basename "$page") matches vtc_param_describe() ($(grep -c '^\.It Va' "$tmp/want") parameters)"
