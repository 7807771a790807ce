#!/bin/sh
# The whole tree follows .clang-format (docs/conventions.md §9): every C and
# C++ source of the repository, formatted by clang-format 14 (Debian 12's; other
# versions lay out some constructs differently), must be unchanged.
#   check_format.sh SOURCE_DIR [CLANG_FORMAT]
# Exit 0: all files formatted; 1: some are not (listed, with the first diff
# lines of each); 77 (a CTest skip): no clang-format 14 here.
set -u
src=$1
cf=${2:-}
if [ -z "$cf" ]; then
    for c in clang-format-14 clang-format; do
        if command -v "$c" > /dev/null 2>&1; then cf=$c; break; fi
    done
fi
if [ -z "$cf" ] || ! "$cf" --version 2> /dev/null | grep -q 'version 14\.'; then
    echo "check_format: no clang-format 14 (apt-get install clang-format-14): skipped"
    exit 77
fi
cd "$src" || exit 1
if [ -e .git ] && git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    files=$(git ls-files '*.c' '*.h' '*.cpp')
else
    files=$(find . -path ./.git -prune -o -path './build*' -prune -o \
        \( -name '*.c' -o -name '*.h' -o -name '*.cpp' \) -type f -print | sed 's|^\./||')
fi
bad=0
n=0
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
for f in $files; do
    n=$((n + 1))
    "$cf" --style=file "$f" > "$tmp" 2> /dev/null || { echo "check_format: $f: clang-format failed"; bad=$((bad + 1)); continue; }
    if ! cmp -s "$f" "$tmp"; then
        echo "check_format: $f is not formatted (clang-format-14 -i $f):"
        diff "$f" "$tmp" | head -n 8
        bad=$((bad + 1))
    fi
done
if [ "$n" -eq 0 ]; then
    echo "check_format: no source files found under $src"
    exit 1
fi
echo "check_format: $n files, $bad not formatted"
[ "$bad" -eq 0 ]
